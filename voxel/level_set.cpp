#include "voxel/level_set.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetMeasure.h>
#include <openvdb/tools/MeshToVolume.h>

#include <cmath>
#include <mutex>
#include <vector>

#include "approx/errors.h"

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
  MeshAdapter(const Mesh& mesh, const openvdb::math::Transform& transform) : mesh_(mesh), transform_(transform) {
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
    pos = transform_.worldToIndex(openvdb::Vec3d(q.x, q.y, q.z));
  }

 private:
  struct Polygon { Index face; Index fan; };
  const Mesh& mesh_;
  const openvdb::math::Transform& transform_;
  std::vector<Polygon> polygons_;
  std::vector<std::array<Index, 3>> fan_;
};
}  // namespace

LevelSetMeasures measure_level_set(const Mesh& mesh, double voxel_size) {
  if (!(voxel_size > 0) || !std::isfinite(voxel_size)) throw PreconditionError("voxel size must be positive and finite");
  if (mesh.num_faces() == 0) throw PreconditionError("cannot make a level set of a mesh without faces");
  initialize_openvdb();
  const openvdb::math::Transform::Ptr transform = openvdb::math::Transform::createLinearTransform(voxel_size);
  const MeshAdapter adapter(mesh, *transform);
  const float half_width = static_cast<float>(openvdb::LEVEL_SET_HALF_WIDTH);
  openvdb::util::NullInterrupter interrupter;
  const openvdb::FloatGrid::Ptr grid =
      openvdb::tools::meshToVolume<openvdb::FloatGrid>(interrupter, adapter, *transform, half_width, half_width);
  LevelSetMeasures m;
  m.active_voxels = static_cast<size_t>(grid->activeVoxelCount());
  m.volume = openvdb::tools::levelSetVolume(*grid);
  return m;
}

}  // namespace meshpro::voxel
