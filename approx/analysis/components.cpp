#include "approx/analysis/components.h"

#include <vector>

namespace meshpro {

size_t label_components(const Mesh& mesh, std::vector<Index>& component) {
  component.assign(mesh.num_faces(), kInvalid);
  size_t count = 0;
  std::vector<Index> stack;
  for (Index seed = 0; seed < mesh.num_faces(); ++seed) {
    if (component[seed] != kInvalid) continue;
    component[seed] = static_cast<Index>(count);
    stack.assign(1, seed);
    while (!stack.empty()) {
      const Index f = stack.back();
      stack.pop_back();
      mesh.for_each_face_halfedge(f, [&](Index h) {
        const Index g = mesh.face(Mesh::opposite(h));
        if (g != kInvalid && component[g] == kInvalid) {
          component[g] = static_cast<Index>(count);
          stack.push_back(g);
        }
      });
    }
    ++count;
  }
  return count;
}

size_t count_components(const Mesh& mesh) {
  std::vector<Index> component;
  return label_components(mesh, component);
}

size_t count_boundary_loops(const Mesh& mesh) {
  std::vector<char> seen(mesh.num_halfedges(), 0);
  size_t loops = 0;
  for (Index h = 0; h < mesh.num_halfedges(); ++h) {
    if (!mesh.is_boundary_halfedge(h) || seen[h]) continue;
    ++loops;
    for (Index g = h; !seen[g]; g = mesh.next(g)) seen[g] = 1;
  }
  return loops;
}

}  // namespace meshpro
