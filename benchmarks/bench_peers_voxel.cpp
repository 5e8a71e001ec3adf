// meshpro's voxel union against OpenVDB's mesh -> level set -> CSG -> mesh pipeline called
// directly on the same spheres (bench_peers.h).
#include <openvdb/openvdb.h>
#include <openvdb/tools/Composite.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <string>
#include <vector>

#include "bench_peers.h"
#include "exact/self_intersections.h"
#include "voxel/level_set_operations.h"

namespace meshpro::bench {

void bench_voxel_union(const Options& options, const std::string& input, const Mesh& a, const Mesh& b) {
  const size_t faces = a.num_faces() + b.num_faces();
  for (const int per_radius : {128, 256}) {
    const double voxel = 1.0 / per_radius;  // the spheres' radius is 1
    const std::string operation = "union (voxel r/" + std::to_string(per_radius) + ")";
    measure(options, operation, input, faces, "meshpro", [&] {
      voxel::VoxelSettings settings;
      settings.voxel_size = voxel;
      settings.operation = "-union";
      settings.check = exact::zero_area_or_crossing_defect;  // as meshpro checks every voxel result
      const double t0 = now();
      const Mesh out = voxel::voxel_boolean(a, b, BooleanOp::Union, settings);
      return Sample{seconds_since(t0), out.num_faces()};
    });
    measure(options, operation, input, faces, "OpenVDB", [&] {
      openvdb::initialize();
      auto transform = openvdb::math::Transform::createLinearTransform(voxel);
      auto to_vdb = [&](const Mesh& m, std::vector<openvdb::Vec3s>& points, std::vector<openvdb::Vec3I>& triangles) {
        for (const Vec3& p : m.positions()) points.emplace_back(float(p.x), float(p.y), float(p.z));
        for (Index f = 0; f < m.num_faces(); ++f)
          m.for_each_fan_triangle(f, [&](Index i, Index j, Index k) { triangles.emplace_back(i, j, k); });
      };
      std::vector<openvdb::Vec3s> pa, pb;
      std::vector<openvdb::Vec3I> ta, tb;
      std::vector<openvdb::Vec4I> no_quads;
      to_vdb(a, pa, ta);
      to_vdb(b, pb, tb);
      const double t0 = now();
      auto ga = openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(*transform, pa, ta, no_quads, 3.0f);
      auto gb = openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(*transform, pb, tb, no_quads, 3.0f);
      openvdb::tools::csgUnion(*ga, *gb);
      std::vector<openvdb::Vec3s> points;
      std::vector<openvdb::Vec3I> triangles;
      std::vector<openvdb::Vec4I> quads;
      openvdb::tools::volumeToMesh(*ga, points, triangles, quads, 0.0, 0.0);
      return Sample{seconds_since(t0), triangles.size() + quads.size()};
    });
    if (options.quick) break;  // one voxel size keeps the ctest run short
  }
}

}  // namespace meshpro::bench
