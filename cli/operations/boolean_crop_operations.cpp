// The registry's entries for booleans and crops, exact (exact/) or through level sets after -boolean voxel (voxel/).
#include <array>
#include <string>

#include "approx/common/boolean_op.h"
#include "approx/common/errors.h"
#include "cli/operations/families.h"
#include "cli/operations/operation_support.h"
#include "exact/boolean.h"
#include "exact/crop.h"
#include "exact/exact_mesh.h"
#include "exact/self_intersections.h"

namespace meshpro::cli {

namespace {

void run_crop(Context& c, const Arguments& a, bool cap) {
  // exact::crop checks what a cap needs (a mesh free of crossings) where it needs to.
  exact::ExactMesh& mesh = exact_working_mesh(c);
  const bool had_faces = !mesh.empty();
  exact::CropReport r;
  exact::crop(mesh, a[0].number, a[1].number, a[2].number, a[3].number, cap, &r);
  std::string text = std::to_string(r.clipped_faces) + " faces clipped, " + std::to_string(r.in_plane_kept) +
                     " in-plane faces kept (facing the negative side), " + std::to_string(r.in_plane_dropped) +
                     " dropped";
  if (cap) text += "; cap: " + std::to_string(r.cap_loops) + " loops, " + std::to_string(r.cap_faces) + " triangles";
  log_line(c, cap ? "cropcap" : "crop", text);
  if (had_faces && mesh.empty())
    log_line(c, cap ? "cropcap" : "crop",
             std::string(cap ? "-cropcap" : "-crop") +
                 ": the result is empty: no part of the mesh lies on the positive side of the plane",
             LogLevel::Warning);
}

// Why an exact boolean's result is empty, given which operands have faces and enclose volume.
std::string why_empty(BooleanOp kind, const std::string& file, std::array<bool, 2> has_faces,
                      std::array<bool, 2> encloses) {
  const std::string names[2] = {"the working mesh", file};
  if (kind == BooleanOp::Union) return "neither operand encloses any volume";
  for (int k = 0; k < (kind == BooleanOp::Intersection ? 2 : 1); ++k) {
    if (!has_faces[k]) return names[k] + " is empty";
    if (!encloses[k]) return names[k] + " encloses no volume";
  }
  return kind == BooleanOp::Intersection ? "the solids do not overlap" : file + " covers the whole working solid";
}

void run_voxel_boolean(Context& c, const Arguments& a, BooleanOp kind, const std::string& op) {
  run_voxel(c, op, c.voxel_size, [&](const voxel::VoxelSettings& s, voxel::VoxelReport* r) {
    return voxel::voxel_boolean(c.mesh, *a[0].mesh, kind, s, r);
  });
}

void run_exact_boolean(Context& c, const Arguments& a, BooleanOp kind, const std::string& op) {
  const std::array<bool, 2> has_faces = {c.exact_mesh ? !c.exact_mesh->empty() : c.mesh.num_faces() > 0,
                                         a[0].mesh->num_faces() > 0};
  exact::BooleanReport r;
  exact::SolidOperand first{nullptr, "the working mesh"};
  exact::SolidOperand second{nullptr, a[0].text};
  if (!c.exact_mesh && exact::is_closed_outward_triangle_mesh(c.mesh) &&
      exact::is_closed_outward_triangle_mesh(*a[0].mesh) &&
      !read_as_double_sided(c.mesh, c.mesh_is_input ? c.input_soup.get() : nullptr) &&
      !read_as_double_sided(*a[0].mesh, a[0].soup.get())) {
    // Two solids of doubles with nothing to prepare, read where they are: no copy of either.
    c.exact_mesh = std::make_shared<exact::ExactMesh>(exact::boolean_of_doubles(c.mesh, *a[0].mesh, kind, &r));
  } else {
    exact::ExactMesh& mesh = exact_working_solid(c);
    exact::ExactMesh other = exact_solid(*a[0].mesh, a[0].soup.get());
    first.mesh = &mesh;
    second.mesh = &other;
    exact::checked_boolean(first, second, kind, &r);
  }
  log_line(c, op,
           "exact arrangement: " + std::to_string(r.arrangement.cut_faces) + " faces cut, " +
               std::to_string(r.arrangement.constructed_points) + " points constructed, " +
               std::to_string(r.arrangement.components) + " connected parts");
  for (const exact::SolidOperand* operand : {&first, &second})
    if (operand->turned_shells > 0)
      log_line(c, op, "-" + op + ": " + operand->name + ": " + turned_shells_text(operand->turned_shells),
               LogLevel::Warning);
  const std::string names[2] = {"the working mesh", a[0].text};
  for (int k = 0; k < 2; ++k)
    if (has_faces[k] && !r.operand_encloses_volume[k])
      log_line(c, op,
               "-" + op + ": " + names[k] +
                   " encloses no volume (its winding number is zero everywhere: every face has a reversed copy), so "
                   "it adds nothing to the result",
               LogLevel::Warning);
  if (c.exact_mesh->empty() && (has_faces[0] || has_faces[1]))
    log_line(c, op,
             "-" + op + ": the result is empty: " + why_empty(kind, a[0].text, has_faces, r.operand_encloses_volume),
             LogLevel::Warning);
  if (r.non_manifold_result)
    log_line(c, op,
             "the result is non-manifold (the solids touch along edges or at vertices): " +
                 std::to_string(r.split_elements) + " vertex copies keep the mesh valid");
}

// Runs the exact boolean. Returns "" when it succeeded, else why the exact path cannot take these
// operands: a failed precondition, or an exception raised inside the exact path (CGAL's, or the
// arrangement's own consistency checks). `intact` is false after such an exception: an exact
// working mesh is then not relied on (a working mesh of doubles is always intact: its copy is
// discarded).
std::string exact_boolean_refusal(Context& c, const Arguments& a, BooleanOp kind, const std::string& op, bool& intact) {
  intact = true;
  try {
    run_exact_boolean(c, a, kind, op);
    return "";
  } catch (const PreconditionError& e) {
    return e.what();
  } catch (const Error&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    intact = false;
    return "-" + op + ": the exact path failed: " + one_line(e.what());
  }
}

void run_boolean(Context& c, const Arguments& a, BooleanOp kind, const std::string& op) {
  if (c.boolean_method == Context::BooleanMethod::Voxel) return run_voxel_boolean(c, a, kind, op);
  const bool from_doubles = !c.exact_mesh;
  bool intact = true;
  const std::string why = exact_boolean_refusal(c, a, kind, op, intact);
  if (why.empty()) return;
  if (!from_doubles && !intact) throw PreconditionError(why + " (on an exact result, which it may have left half cut)");
  if (c.boolean_method == Context::BooleanMethod::Exact)
    throw PreconditionError(why + "; or take the voxel path with -boolean voxel (or auto)");
  // The exact attempt may have fanned or reoriented a copy of doubles we still have.
  if (from_doubles) c.exact_mesh.reset();
  log_line(c, op, why + "; using the voxel path (-boolean auto)", LogLevel::Warning);
  run_voxel_boolean(c, a, kind, op);
}

}  // namespace

std::vector<Operation> boolean_crop_operations() {
  const std::string method_note = " (exact arrangement by winding numbers, or level sets after -boolean voxel)";
  return {
      {"intersect",
       {file("file")},
       "boolean intersection with the solid in file" + method_note,
       [](Context& c, const Arguments& a) { run_boolean(c, a, BooleanOp::Intersection, "intersect"); },
       true,
       Operation::Uses::Exact},
      {"subtract",
       {file("file")},
       "boolean difference: the working solid minus the solid in file" + method_note,
       [](Context& c, const Arguments& a) { run_boolean(c, a, BooleanOp::Difference, "subtract"); },
       true,
       Operation::Uses::Exact},
      {"union",
       {file("file")},
       "boolean union with the solid in file" + method_note,
       [](Context& c, const Arguments& a) { run_boolean(c, a, BooleanOp::Union, "union"); },
       true,
       Operation::Uses::Exact},
      {"crop",
       {real("a", Bound::NonZeroDirection), real("b"), real("c"), real("d")},
       "keep the part on the positive side of the plane ax + by + cz + d = 0, clipping exactly (a face in "
       "the plane is kept when it faces the negative side)",
       [](Context& c, const Arguments& a) { run_crop(c, a, false); },
       true,
       Operation::Uses::Exact},
      {"cropcap",
       {real("a", Bound::NonZeroDirection), real("b"), real("c"), real("d")},
       "-crop, then close a closed input with the planar cap: the result is a closed solid",
       [](Context& c, const Arguments& a) { run_crop(c, a, true); },
       true,
       Operation::Uses::Exact},
      {"boolean",
       {choice("method", {"exact", "voxel", "auto"})},
       "method of the booleans that follow: exact (default; needs operands closed in the winding sense), "
       "voxel (level sets: takes holes, cracks, self-intersections; rounds sharp edges), or auto (exact "
       "when both operands allow it, else voxel with a warning)",
       [](Context& c, const Arguments& a) {
         c.boolean_method = a[0].text == "exact"   ? Context::BooleanMethod::Exact
                            : a[0].text == "voxel" ? Context::BooleanMethod::Voxel
                                                   : Context::BooleanMethod::Auto;
       },
       false,
       Operation::Uses::Nothing},
  };
}

}  // namespace meshpro::cli
