#include "voxel/level_set_operations.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>

#include "approx/common/errors.h"
#include "approx/mesh/bounding_box.h"

namespace meshpro::voxel {

namespace {
class StageTimer {
 public:
  explicit StageTimer(VoxelReport& report) : report_(report), t0_(std::chrono::steady_clock::now()) {}
  void done(const std::string& stage) {
    const auto now = std::chrono::steady_clock::now();
    report_.stage_seconds.emplace_back(stage, std::chrono::duration<double>(now - t0_).count());
    t0_ = now;
  }

 private:
  VoxelReport& report_;
  std::chrono::steady_clock::time_point t0_;
};

std::string memory_size(double bytes) {
  char text[32];
  if (bytes < 1e9)
    std::snprintf(text, sizeof text, "%.0f MB", bytes / 1e6);
  else
    std::snprintf(text, sizeof text, "%.1f GB", bytes / 1e9);
  return text;
}

// Refuses before any allocation what would exhaust the machine: being killed by the kernel
// halfway would tell the user nothing.
void check_memory(const std::vector<std::pair<const Mesh*, double>>& meshes_and_bands, const VoxelSettings& s) {
  double need = 0;
  for (const auto& [mesh, band] : meshes_and_bands) need += estimated_level_set_bytes(*mesh, s.voxel_size, band);
  const double available = available_memory_bytes();
  if (need > available)
    throw PreconditionError(s.operation + ": voxel size " + std::to_string(s.voxel_size) + " needs about " +
                            memory_size(need) + " for the level sets, more than the " + memory_size(available) +
                            " available; use a larger -voxelsize");
}

LevelSet rasterize(const Mesh& mesh, const VoxelSettings& s, const std::string& what, double exterior_band,
                   double interior_band) {
  LevelSetOptions options;
  options.voxel_size = s.voxel_size;
  options.exterior_band = exterior_band;
  options.interior_band = interior_band;
  options.progress_label = s.operation + ": voxelizing " + what;
  try {
    return LevelSet(mesh, options);
  } catch (const PreconditionError& e) {
    throw PreconditionError(s.operation + ": " + what + ": " + e.what());
  }
}

// A mesh with boundary edges is signed by its winding number, whose inside can span a hole
// farther from the surface than the narrow band reaches; the band then grows until it covers the
// spanning surface. Closed meshes never need it.
constexpr double kBand = 3, kWidestBand = 48;

struct Operand {
  const Mesh* mesh;
  std::string what;
  double exterior = kBand, interior = kBand;  // before any widening
};

// The extraction attempts, in order: the settings as given, then less and less adaptivity, then
// uniform extraction at isovalues nudged by these fractions of a voxel (small against the voxel
// path's own error of a voxel or two at sharp edges).
constexpr double kIsovalueShifts[] = {0.03, -0.03, 0.1, -0.1, 0.25, -0.25};

// Extracts the surface and hands it to the settings' check, redoing the extraction until a closed
// surface passes. Returns nullopt when the surface is open (the caller may widen the band); throws
// PreconditionError naming the last defect when no attempt passes.
std::optional<Mesh> extract_checked(const LevelSet& level_set, double isovalue, const VoxelSettings& s,
                                    VoxelReport& report, ExtractionReport& extraction) {
  std::vector<std::pair<double, double>> attempts;  // (adaptivity, shift in voxels)
  for (double a = s.adaptivity; a > 0; a = a < 0.01 ? 0 : a / 2) attempts.push_back({a, 0});
  attempts.push_back({0, 0});
  if (s.check)
    for (const double shift : kIsovalueShifts) attempts.push_back({0, shift});
  report.extractions = 0;
  std::string defect;
  for (const auto& [adaptivity, shift] : attempts) {
    ExtractionOptions options;
    options.isovalue = isovalue + shift * s.voxel_size;
    options.adaptivity = adaptivity;
    options.triangulate = s.triangulate;
    extraction = ExtractionReport{};
    Mesh mesh = level_set.extract(options, &extraction);
    ++report.extractions;
    report.split_vertices = extraction.split_vertices;
    report.dropped_slivers = extraction.dropped_slivers;
    if (extraction.boundary_edges > 0) return std::nullopt;
    defect = s.check ? s.check(mesh) : "";
    if (defect.empty()) {
      report.volume = extraction.volume;
      report.isovalue_shift = shift;
      report.adaptivity = adaptivity;
      return mesh;
    }
    if (report.rejected.empty()) report.rejected = defect;
  }
  throw PreconditionError(s.operation + ": every isosurface extracted (" + std::to_string(report.extractions) +
                          ", at isovalues up to a quarter voxel apart) has " + defect + "; try another -voxelsize");
}

// Rasterizes the operands, combines them in order with `ops` (one fewer than operands), and
// extracts the surface at `isovalue`: the one pipeline behind every voxel operation.
Mesh run_pipeline(const std::vector<Operand>& operands, const std::vector<BooleanOp>& ops, double isovalue,
                  const VoxelSettings& s, VoxelReport& report) {
  bool any_open = false;
  for (const Operand& o : operands) any_open |= !o.mesh->is_closed();
  for (double widen = 1;; widen *= 2) {
    auto widening = [&](const Operand& o) { return o.mesh->is_closed() ? 1.0 : widen; };
    std::vector<std::pair<const Mesh*, double>> need;
    for (const Operand& o : operands) need.push_back({o.mesh, widening(o) * (o.exterior + o.interior)});
    check_memory(need, s);
    report = VoxelReport{};
    StageTimer timer(report);
    std::unique_ptr<LevelSet> result;
    for (size_t k = 0; k < operands.size(); ++k) {
      const Operand& o = operands[k];
      LevelSet level_set = rasterize(*o.mesh, s, o.what, widening(o) * o.exterior, widening(o) * o.interior);
      report.signings.push_back(level_set.signing());
      report.resigned_voxels += level_set.resigned_voxels();
      timer.done("voxelize " + o.what);
      if (!result) {
        result = std::make_unique<LevelSet>(std::move(level_set));
      } else {
        result->combine(level_set, ops[k - 1]);
        timer.done("combine");
      }
    }
    report.active_voxels = result->active_voxels();
    report.band_widening = widen;
    ExtractionReport extraction;
    std::optional<Mesh> mesh = extract_checked(*result, isovalue, s, report, extraction);
    timer.done("extract");
    if (mesh) return std::move(*mesh);
    if (!any_open || kBand * widen * 2 > kWidestBand) {
      const std::string why =
          any_open ? "even with a narrow band of " + std::to_string(static_cast<int>(kBand * widen)) +
                         " voxels: the input's holes are too wide for the winding-number inside test (or it is not "
                         "orientable); fill them first with -fixholes"
                   : "(" + extraction.build.summary() + ")";
      throw PreconditionError(s.operation + ": the isosurface has " + std::to_string(extraction.boundary_edges) +
                              " boundary edges " + why + ", or use a larger -voxelsize");
    }
  }
}

void check_settings(const VoxelSettings& s) {
  if (!(s.voxel_size > 0) || !std::isfinite(s.voxel_size))
    throw PreconditionError(s.operation + ": the voxel size must be positive and finite");
  if (!(s.adaptivity >= 0 && s.adaptivity <= 1))
    throw PreconditionError(s.operation + ": adaptivity must be in [0, 1]");
}
}  // namespace

std::string VoxelReport::summary() const {
  char text[64];
  std::string s = std::to_string(active_voxels) + " active voxels; ";
  for (const auto& [stage, seconds] : stage_seconds) {
    std::snprintf(text, sizeof text, "%s %.3f s, ", stage.c_str(), seconds);
    s += text;
  }
  s += "signed by ";
  for (size_t k = 0; k < signings.size(); ++k) s += (k ? " / " : "") + std::string(signing_name(signings[k]));
  if (resigned_voxels)
    s += "; " + std::to_string(resigned_voxels) + " voxels in crevices the flood fill missed signed by winding number";
  if (split_vertices) s += "; " + std::to_string(split_vertices) + " pinched vertices split";
  if (dropped_slivers) s += "; " + std::to_string(dropped_slivers) + " sliver shells enclosing no voxel dropped";
  if (band_widening > 1)
    s += "; narrow band widened " + std::to_string(static_cast<int>(band_widening)) + "x to close holes";
  if (!rejected.empty()) {
    s += "; extracted " + std::to_string(extractions) + " times until clean (the first had " + rejected + "), the last";
    std::snprintf(text, sizeof text, " at isovalue %+.2f voxels, adaptivity %g", isovalue_shift, adaptivity);
    s += text;
  }
  std::snprintf(text, sizeof text, "; volume %.9g", volume);
  return s + text;
}

Mesh voxel_boolean(const Mesh& a, const Mesh& b, BooleanOp op, const VoxelSettings& s, VoxelReport* report) {
  check_settings(s);
  VoxelReport local;
  Mesh result = run_pipeline({{&a, "the working mesh"}, {&b, "the operand"}}, {op}, 0, s, report ? *report : local);
  // An empty intersection or difference can be the true answer; an empty union of two meshes with
  // faces never is: both operands were thinner than the voxels.
  if (op == BooleanOp::Union && result.num_faces() == 0 && a.num_faces() > 0 && b.num_faces() > 0) {
    const BoundingBox box_a = bounding_box(a), box_b = bounding_box(b);
    double thinnest = std::numeric_limits<double>::infinity();
    for (const BoundingBox* box : {&box_a, &box_b})
      for (int axis = 0; axis < 3; ++axis) thinnest = std::min(thinnest, box->max[axis] - box->min[axis]);
    char text[96];
    std::snprintf(text, sizeof text, "%.3g (-voxelsize %.3g)", thinnest / 4, thinnest / 4 / box_a.radius());
    throw PreconditionError(s.operation + ": the union has no volume at voxel size " + std::to_string(s.voxel_size) +
                            ": both operands are thinner than about two voxels (walls, or solids smaller than a "
                            "voxel); a voxel size of at most a quarter of their thinnest wall holds them: at most " +
                            text + " for their thinnest extent");
  }
  return result;
}

Mesh voxel_remesh(const Mesh& mesh, const VoxelSettings& s, VoxelReport* report) {
  check_settings(s);
  VoxelReport local;
  Mesh result = run_pipeline({{&mesh, "the mesh"}}, {}, 0, s, report ? *report : local);
  if (result.num_faces() == 0)
    throw PreconditionError(s.operation + ": the mesh encloses no volume at voxel size " +
                            std::to_string(s.voxel_size) +
                            " (an open sheet, or walls thinner than a voxel); nothing to remesh, or use a smaller "
                            "-voxelsize");
  return result;
}

Mesh offset_solid(const Mesh& mesh, double distance, const VoxelSettings& s, VoxelReport* report) {
  check_settings(s);
  if (!std::isfinite(distance)) throw PreconditionError(s.operation + ": the distance must be finite");
  // The band must reach the offset surface, with two voxels to spare for the extraction's stencil.
  const double reach = std::abs(distance) / s.voxel_size + 2;
  Operand operand{&mesh, "the mesh"};
  if (distance > 0) operand.exterior = std::max(kBand, reach);
  if (distance < 0) operand.interior = std::max(kBand, reach);
  VoxelReport local;
  return run_pipeline({operand}, {}, distance, s, report ? *report : local);
}

}  // namespace meshpro::voxel
