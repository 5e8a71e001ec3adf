#include "voxel/level_set.h"

#include <openvdb/math/Proximity.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Composite.h>
#include <openvdb/tools/LevelSetMeasure.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/SignedFloodFill.h>
#include <openvdb/tools/VolumeToMesh.h>
#include <openvdb/tree/LeafManager.h>
#include <tbb/concurrent_vector.h>
#include <tbb/parallel_for.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <mutex>
#include <optional>
#include <vector>

#include "approx/analysis/components.h"
#include "approx/analysis/normals_curvature.h"
#include "approx/analysis/winding_number.h"
#include "approx/common/errors.h"
#include "approx/common/progress.h"
#include "approx/mesh/bounding_box.h"

namespace meshpro::voxel {

namespace {
void initialize_openvdb() {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}

// OpenVDB's MeshDataAdapter concept over our mesh. Triangles and quads are read straight from
// the halfedges; only polygons of five or more corners are fanned into an index list.
class MeshAdapter {
 public:
  // The transform is linear with no offset: index-space points are world points over the voxel
  // size, one multiplication rather than OpenVDB's virtual map per corner.
  MeshAdapter(const Mesh& mesh, double voxel_size) : mesh_(mesh), inverse_voxel_(1 / voxel_size) {
    for (Index f = 0; f < mesh.num_faces(); ++f) {
      const size_t n = mesh.face_degree(f);
      if (n <= 4) {
        polygons_.push_back({f, kInvalid});
        continue;
      }
      std::vector<Index> corners;
      mesh.for_each_face_halfedge(f, [&](Index h) { corners.push_back(mesh.to_vertex(h)); });
      for (size_t k = 1; k + 1 < n; ++k) {
        polygons_.push_back({kInvalid, static_cast<Index>(fan_.size())});
        fan_.push_back({corners[0], corners[k], corners[k + 1]});
      }
    }
  }
  size_t polygonCount() const { return polygons_.size(); }
  size_t pointCount() const { return mesh_.num_vertices(); }
  size_t vertexCount(size_t n) const {
    return polygons_[n].face == kInvalid ? 3 : mesh_.face_degree(polygons_[n].face);
  }
  void getIndexSpacePoint(size_t n, size_t v, openvdb::Vec3d& pos) const {
    const Polygon& p = polygons_[n];
    Index vertex;
    if (p.face == kInvalid) {
      vertex = fan_[p.fan][v];
    } else {
      Index h = mesh_.face_halfedge(p.face);
      for (size_t i = 0; i < v; ++i) h = mesh_.next(h);
      vertex = mesh_.to_vertex(h);
    }
    const Vec3& q = mesh_.position(vertex);
    pos = openvdb::Vec3d(q.x * inverse_voxel_, q.y * inverse_voxel_, q.z * inverse_voxel_);
  }

 private:
  struct Polygon {
    Index face;
    Index fan;
  };
  const Mesh& mesh_;
  const double inverse_voxel_;
  std::vector<Polygon> polygons_;
  std::vector<std::array<Index, 3>> fan_;
};

// Shows OpenVDB's own progress percentages; never interrupts (Ctrl-C ends the process, and
// meshpro's signal handler removes the pending output temporary).
class ProgressInterrupter : public openvdb::util::NullInterrupter {
 public:
  explicit ProgressInterrupter(const std::string& label) : progress_(label.empty() ? nullptr : new Progress(label)) {}
  bool wasInterrupted(int percent = -1) override {
    if (progress_ && percent >= 0) progress_->update(percent / 100.0);
    return false;
  }

 private:
  std::unique_ptr<Progress> progress_;
};

// Flips to negative every active voxel whose centre the winding number puts inside, then lets
// OpenVDB propagate the signs to the inactive tiles.
void sign_by_winding_number(openvdb::FloatGrid& grid, const Mesh& mesh) {
  const WindingNumber winding(mesh);
  const openvdb::math::Transform& transform = grid.transform();
  openvdb::tree::LeafManager<openvdb::FloatTree> leaves(grid.tree());
  leaves.foreach ([&](openvdb::FloatTree::LeafNodeType& leaf, size_t) {
    for (auto it = leaf.beginValueOn(); it; ++it) {
      const openvdb::Vec3d p = transform.indexToWorld(it.getCoord());
      if (std::abs(winding(Vec3{p.x(), p.y(), p.z()})) >= 0.5) it.setValue(-std::abs(*it));
    }
  });
  openvdb::tools::signedFloodFill(grid.tree());
}

// OpenVDB signs a closed mesh by flooding the outside through the voxels the surface does not
// cross, and calls inside what the flood misses. A crevice narrower than about two voxels is
// crossed everywhere, so the flood never enters it and the crevice is filled: on EMBER case 582's
// operand a 37-degree groove was filled 3.3 voxels deep, and a cavity behind a narrow neck would be
// filled whole. So each voxel signed inside is checked against the side of the closest polygon
// OpenVDB found for it; only where that says outside is the winding number asked, and it decides
// (the polygon's side alone would mislead near a shell inside another shell, or past a sharp
// edge). Voxels within a hundredth of a voxel of the surface or of their polygon's plane keep
// their sign (a vertex of the mesh can sit on a voxel, where the winding number is undefined),
// and so do those it leaves in doubt. Returns how many voxels changed sign.
size_t correct_signs_by_nearest_polygon(openvdb::FloatGrid& grid, const openvdb::Int32Grid& nearest_polygon,
                                        const MeshAdapter& adapter, const Mesh& mesh) {
  using Leaf = openvdb::FloatTree::LeafNodeType;
  auto corner = [&](size_t polygon, size_t k) {
    openvdb::Vec3d p;
    adapter.getIndexSpacePoint(polygon, k, p);
    return p;
  };
  // Outward or inward as a whole, by the enclosed volume's sign (in index space; only its sign counts).
  double six_volume = 0;
  for (size_t n = 0; n < adapter.polygonCount(); ++n)
    for (size_t k = 1; k + 1 < adapter.vertexCount(n); ++k)
      six_volume += corner(n, 0).dot(corner(n, k).cross(corner(n, k + 1)));
  const double outward = six_volume < 0 ? -1 : 1;
  // In voxels: positive outside the closest polygon's plane, negative inside.
  auto side_of_nearest = [&](const openvdb::Vec3d& p, size_t polygon) {
    double best = std::numeric_limits<double>::infinity(), side = 0;
    for (size_t k = 1; k + 1 < adapter.vertexCount(polygon); ++k) {
      const openvdb::Vec3d a = corner(polygon, 0), b = corner(polygon, k), c = corner(polygon, k + 1);
      openvdb::Vec3d uvw;
      const openvdb::Vec3d q = openvdb::math::closestPointOnTriangleToPoint(a, b, c, p, uvw);
      const double distance = (p - q).lengthSqr();
      const openvdb::Vec3d normal = (b - a).cross(c - a);
      const double length = normal.length();
      if (distance < best && length > 0) best = distance, side = (p - q).dot(normal) / length;
    }
    return outward * side;
  };
  constexpr double kOnSurface = 0.01;  // voxels
  const float on_surface = static_cast<float>(kOnSurface * grid.voxelSize()[0]);
  tbb::concurrent_vector<std::pair<Leaf*, openvdb::Index>> disputed;
  openvdb::tree::LeafManager<openvdb::FloatTree> leaves(grid.tree());
  leaves.foreach ([&](Leaf& leaf, size_t) {
    const auto* polygons = nearest_polygon.tree().probeConstLeaf(leaf.origin());
    if (!polygons) return;
    for (auto it = leaf.beginValueOn(); it; ++it) {
      if (*it > -on_surface) continue;  // the flood reached it: outside, or on the surface
      const openvdb::Int32 polygon = polygons->getValue(it.pos());
      if (polygon < 0 || static_cast<size_t>(polygon) >= adapter.polygonCount()) continue;
      const openvdb::Coord ijk = it.getCoord();
      const double side = side_of_nearest(openvdb::Vec3d(ijk.x(), ijk.y(), ijk.z()), static_cast<size_t>(polygon));
      if (side > kOnSurface) disputed.push_back({&leaf, it.pos()});
    }
  });
  if (disputed.empty()) return 0;
  const WindingNumber winding(mesh);
  const openvdb::math::Transform& transform = grid.transform();
  std::atomic<size_t> flipped{0};
  tbb::parallel_for(size_t(0), disputed.size(), [&](size_t i) {
    Leaf& leaf = *disputed[i].first;
    const openvdb::Index pos = disputed[i].second;
    const openvdb::Vec3d p = transform.indexToWorld(leaf.offsetToGlobalCoord(pos));
    const double w = std::abs(winding(Vec3{p.x(), p.y(), p.z()}));
    if (w < 0.25) {
      leaf.setValueOnly(pos, -leaf.getValue(pos));
      ++flipped;
    }
  });
  // A cavity behind a narrow neck is flooded by nothing: its band voxels are now outside, and
  // the inactive tiles inside it follow them.
  if (flipped > 0) openvdb::tools::signedFloodFill(grid.tree());
  return flipped;
}

double signed_volume(const std::vector<openvdb::Vec3s>& points, const std::vector<openvdb::Vec3I>& triangles,
                     const std::vector<openvdb::Vec4I>& quads) {
  auto tet = [&](unsigned a, unsigned b, unsigned c) {
    const openvdb::Vec3d p(points[a]), q(points[b]), r(points[c]);
    return p.dot(q.cross(r));
  };
  double six = 0;
  for (const openvdb::Vec3I& t : triangles) six += tet(t[0], t[1], t[2]);
  for (const openvdb::Vec4I& q : quads) six += tet(q[0], q[1], q[2]) + tet(q[0], q[2], q[3]);
  return six / 6;
}
// Removes the components enclosing less than `min_volume`: shells of no thickness where the sign
// flickers on an open sheet (its winding number hovers at 1/2), which a real solid never makes.
size_t drop_slivers(Mesh& mesh, double min_volume) {
  std::vector<Index> component;
  const size_t count = label_components(mesh, component);
  std::vector<double> six_volume(count, 0);
  for (Index f = 0; f < mesh.num_faces(); ++f) {
    const Index h0 = mesh.face_halfedge(f);
    const Vec3& p = mesh.position(mesh.to_vertex(h0));
    for (Index h = mesh.next(h0); mesh.next(h) != h0; h = mesh.next(h))
      six_volume[component[f]] +=
          dot(p, cross(mesh.position(mesh.to_vertex(h)), mesh.position(mesh.to_vertex(mesh.next(h)))));
  }
  size_t dropped = 0;
  for (double& v : six_volume) dropped += std::abs(v) / 6 < min_volume;
  if (dropped == 0) return 0;
  const PolygonSoup soup = mesh.to_soup();
  PolygonSoup kept;
  std::vector<uint32_t> new_index(soup.points.size(), kInvalid);
  for (size_t f = 0; f < soup.num_faces(); ++f) {
    if (std::abs(six_volume[component[f]]) / 6 < min_volume) continue;
    for (uint32_t k = soup.face_offsets[f]; k < soup.face_offsets[f + 1]; ++k) {
      uint32_t& index = new_index[soup.face_vertices[k]];
      if (index == kInvalid) {
        index = static_cast<uint32_t>(kept.points.size());
        kept.points.push_back(soup.points[soup.face_vertices[k]]);
      }
      kept.face_vertices.push_back(index);
    }
    kept.close_face();
  }
  mesh = Mesh::from_soup(kept);
  return dropped;
}
}  // namespace

const char* signing_name(Signing signing) {
  return signing == Signing::FloodFill ? "flood fill from outside" : "winding number";
}

struct LevelSet::Impl {
  openvdb::FloatGrid::Ptr grid;
  Signing signing = Signing::FloodFill;
  size_t resigned_voxels = 0;
  double voxel_size = 0;
};

LevelSet::LevelSet(const Mesh& mesh, const LevelSetOptions& options) : impl_(std::make_unique<Impl>()) {
  const double h = options.voxel_size;
  if (!(h > 0) || !std::isfinite(h)) throw PreconditionError("voxel size must be positive and finite");
  if (mesh.num_faces() == 0) throw PreconditionError("cannot make a level set of a mesh without faces");
  const BoundingBox box = bounding_box(mesh);
  // OpenVDB's coordinates are 32-bit integers; leave room for the band and the tree's root.
  const double extent = std::max({std::abs(box.min.x), std::abs(box.min.y), std::abs(box.min.z), std::abs(box.max.x),
                                  std::abs(box.max.y), std::abs(box.max.z)});
  if (extent / h + options.exterior_band + 16 > 1e9)
    throw PreconditionError("voxel size " + std::to_string(h) + " is too small for coordinates as large as " +
                            std::to_string(extent) + " (the grid index would overflow)");
  initialize_openvdb();
  impl_->voxel_size = h;
  impl_->signing = mesh.is_closed() ? Signing::FloodFill : Signing::WindingNumber;
  const openvdb::math::Transform::Ptr transform = openvdb::math::Transform::createLinearTransform(h);
  const MeshAdapter adapter(mesh, h);
  ProgressInterrupter interrupter(options.progress_label);
  if (impl_->signing == Signing::FloodFill) {
    // OpenVDB would drop the band of surfaces its flood leaves inside (taking them for the inner
    // parts of overlapping shells), and with it the band around a cavity behind a narrow neck,
    // whose sign the winding number below restores. Inner shells stay inside by that number too.
    openvdb::Int32Grid nearest_polygon;
    impl_->grid = openvdb::tools::meshToVolume<openvdb::FloatGrid>(
        interrupter, adapter, *transform, static_cast<float>(options.exterior_band),
        static_cast<float>(options.interior_band), openvdb::tools::DISABLE_INTERSECTING_VOXEL_REMOVAL,
        &nearest_polygon);
    impl_->resigned_voxels = correct_signs_by_nearest_polygon(*impl_->grid, nearest_polygon, adapter, mesh);
  } else {
    // The distance field is unsigned (one band width), the sign comes from the winding number.
    const float band = static_cast<float>(std::max(options.exterior_band, options.interior_band));
    impl_->grid = openvdb::tools::meshToVolume<openvdb::FloatGrid>(interrupter, adapter, *transform, band, band,
                                                                   openvdb::tools::UNSIGNED_DISTANCE_FIELD);
    sign_by_winding_number(*impl_->grid, mesh);
  }
  impl_->grid->setGridClass(openvdb::GRID_LEVEL_SET);
}

LevelSet::~LevelSet() = default;
LevelSet::LevelSet(LevelSet&&) noexcept = default;
LevelSet& LevelSet::operator=(LevelSet&&) noexcept = default;

size_t LevelSet::resigned_voxels() const { return impl_->resigned_voxels; }
Signing LevelSet::signing() const { return impl_->signing; }
double LevelSet::voxel_size() const { return impl_->voxel_size; }
size_t LevelSet::active_voxels() const { return static_cast<size_t>(impl_->grid->activeVoxelCount()); }
double LevelSet::volume() const {
  return impl_->grid->activeVoxelCount() == 0 ? 0 : openvdb::tools::levelSetVolume(*impl_->grid);
}

void LevelSet::combine(LevelSet& other, BooleanOp op) {
  if (other.impl_->voxel_size != impl_->voxel_size) throw PreconditionError("level sets of different voxel sizes");
  openvdb::FloatGrid& a = *impl_->grid;
  openvdb::FloatGrid& b = *other.impl_->grid;
  switch (op) {
    case BooleanOp::Union:
      openvdb::tools::csgUnion(a, b);
      break;
    case BooleanOp::Intersection:
      openvdb::tools::csgIntersection(a, b);
      break;
    case BooleanOp::Difference:
      openvdb::tools::csgDifference(a, b);
      break;
  }
}

Mesh LevelSet::extract(const ExtractionOptions& options, ExtractionReport* report_out) const {
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> quads;
  openvdb::tools::volumeToMesh(*impl_->grid, points, triangles, quads, options.isovalue, options.adaptivity);
  // OpenVDB's winding depends on its conventions, not ours: orient by the enclosed volume.
  const double enclosed = signed_volume(points, triangles, quads);
  const bool reverse = enclosed < 0;
  PolygonSoup soup;
  soup.points.reserve(points.size());
  for (const openvdb::Vec3s& p : points) soup.points.push_back({p.x(), p.y(), p.z()});
  auto add = [&](std::initializer_list<unsigned> corners) {
    if (reverse)
      soup.face_vertices.insert(soup.face_vertices.end(), std::rbegin(corners), std::rend(corners));
    else
      soup.face_vertices.insert(soup.face_vertices.end(), corners.begin(), corners.end());
    soup.close_face();
  };
  for (const openvdb::Vec3I& t : triangles) add({t[0], t[1], t[2]});
  for (const openvdb::Vec4I& q : quads) {
    if (!options.triangulate) {
      add({q[0], q[1], q[2], q[3]});
      continue;
    }
    const double d02 = (points[q[0]] - points[q[2]]).lengthSqr(), d13 = (points[q[1]] - points[q[3]]).lengthSqr();
    if (d02 <= d13)
      add({q[0], q[1], q[2]}), add({q[0], q[2], q[3]});
    else
      add({q[0], q[1], q[3]}), add({q[1], q[2], q[3]});
  }
  ExtractionReport local;
  ExtractionReport& report = report_out ? *report_out : local;
  // OpenVDB's arrays are copied into the soup: release them before the mesh doubles the memory.
  std::vector<openvdb::Vec3s>().swap(points);
  std::vector<openvdb::Vec3I>().swap(triangles);
  std::vector<openvdb::Vec4I>().swap(quads);
  // volumeToMesh emits each point once (one per surface cell or edge group): no merge needed.
  // Its surface is almost always a closed manifold, built by the fast path; the rare
  // non-manifold configurations take the repairing builder, which splits them.
  std::optional<Mesh> clean = Mesh::from_closed_manifold_soup(soup);
  Mesh mesh = clean ? std::move(*clean) : Mesh::from_soup(soup, &report.build, /*points_distinct=*/true);
  report.split_vertices = report.build.split_nonmanifold_vertices;
  report.volume = std::abs(enclosed);
  report.dropped_slivers = drop_slivers(mesh, 0.25 * impl_->voxel_size * impl_->voxel_size * impl_->voxel_size);
  report.boundary_edges = 0;
  for (Index e = 0; e < mesh.num_edges(); ++e) report.boundary_edges += mesh.is_boundary_edge(e);
  return mesh;
}

double estimated_level_set_bytes(const Mesh& mesh, double voxel_size, double band_voxels) {
  double area = 0;
  for (Index f = 0; f < mesh.num_faces(); ++f) area += face_area(mesh, f);
  // What a voxel boolean peaks at per voxel of this estimate: the grids while rasterizing and
  // combining, then the extracted mesh and its exact check beside them. The figure has headroom
  // over the peaks seen; VoxelBoolean.MemoryEstimateBoundsThePeakOfALargeDefaultCase keeps it there.
  constexpr double kBytesPerActiveVoxel = 140;
  const double active = area / (voxel_size * voxel_size) * std::max(band_voxels, 1.0);
  return active * kBytesPerActiveVoxel + 16.0 * mesh.num_faces();
}

double available_memory_bytes() {
  double available = std::numeric_limits<double>::infinity();
  if (const char* limit = std::getenv("MESHPRO_MEMORY_LIMIT_MB")) {
    const double megabytes = std::atof(limit);
    if (megabytes > 0) available = megabytes * 1e6;
  }
  std::ifstream meminfo("/proc/meminfo");
  for (std::string line; std::getline(meminfo, line);)
    if (line.rfind("MemAvailable:", 0) == 0)
      available = std::min(available, std::atof(line.c_str() + 13) * 1024);  // kB
  std::ifstream limit("/sys/fs/cgroup/memory.max"), usage("/sys/fs/cgroup/memory.current");
  double max_bytes, current_bytes;
  if (limit >> max_bytes && usage >> current_bytes) available = std::min(available, max_bytes - current_bytes);
  return available;
}

}  // namespace meshpro::voxel
