#include "inputs.h"

#include <malloc.h>
#include <sys/stat.h>

#include <cmath>
#include <string>

#include "approx/io/mesh_io.h"
#include "approx/surfaces/primitive_shapes.h"

namespace meshpro::bench {

namespace {
// A cube of n x n quads per side projected onto the unit sphere: 6 n^2 quads.
Mesh quad_sphere(int n) {
  Mesh m = box_grid(n, {2, 2, 2});
  for (Vec3& p : m.positions_for_update()) p = normalized(p - Vec3(1, 1, 1));
  return m;
}

Input save(const Options& options, const std::string& name, const Mesh& mesh) {
  Input in{name, mesh.num_faces(), options.work_dir + "/" + name + ".ply"};
  write_mesh(mesh, in.ply);
  return in;
}
}  // namespace

std::vector<Input> standard_inputs(const Options& options, InputKind kind) {
  std::vector<Input> inputs;
  const std::vector<std::pair<std::string, int>> sizes =
      kind == InputKind::Triangles
          ? std::vector<std::pair<std::string, int>>{{"sphere-20k", 32}, {"sphere-200k", 100}, {"sphere-1.3M", 256}}
          : std::vector<std::pair<std::string, int>>{
                {"quadsphere-20k", 58}, {"quadsphere-200k", 183}, {"quadsphere-1.3M", 466}};
  for (const auto& [name, n] : sizes) {
    inputs.push_back(save(options, name, kind == InputKind::Triangles ? geodesic_sphere(n) : quad_sphere(n)));
    if (options.quick) break;
  }
  if (!options.quick && !options.shared_meshes.empty()) {
    // The real meshes of ../shared/meshes/real: the clean closed ones (triangles, or quads for
    // Catmull-Clark) and the large scans.
    const std::vector<const char*> files =
        kind == InputKind::Triangles
            ? std::vector<const char*>{"clean/spot.obj", "clean/fandisk.obj", "clean/bunny_watertight.off",
                                       "big/armadillo_loop1.ply", "big/stanford-bunny_mid2.ply"}
            : std::vector<const char*>{"polygon/horse_quad.obj", "polygon/fandisk_quads.off"};
    for (const char* file : files) {
      const std::string path = options.shared_meshes + "/" + file;
      struct stat st;
      if (::stat(path.c_str(), &st) != 0) continue;
      std::string name = file;
      name = name.substr(name.find('/') + 1);
      name = name.substr(0, name.find('.'));
      inputs.push_back(save(options, name, read_mesh(path)));
    }
  }
  malloc_trim(0);  // give the inputs' memory back, so forked cases start small
  return inputs;
}

}  // namespace meshpro::bench
