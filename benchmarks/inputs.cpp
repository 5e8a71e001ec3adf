#include "inputs.h"

#include <sys/stat.h>

#include "approx/io.h"
#include "approx/primitives.h"

namespace meshpro::bench {

std::vector<Input> standard_inputs(const Options& options) {
  std::vector<Input> inputs;
  inputs.push_back({"sphere-20k", geodesic_sphere(32)});
  if (options.quick) return inputs;
  inputs.push_back({"sphere-200k", geodesic_sphere(100)});
  inputs.push_back({"sphere-1.3M", geodesic_sphere(256)});
  if (!options.shared_meshes.empty()) {
    for (const char* name : {"armadillo_loop1", "stanford-bunny_mid2"}) {
      const std::string path = options.shared_meshes + "/big/" + name + ".ply";
      struct stat st;
      if (::stat(path.c_str(), &st) == 0) inputs.push_back({name, read_mesh(path)});
    }
  }
  return inputs;
}

}  // namespace meshpro::bench
