#pragma once
// Connected components and boundary loops.
#include <vector>

#include "approx/mesh/mesh.h"

namespace meshpro {

// Labels each face with its connected component through shared edges (faces that share a vertex
// share a fan, so this is vertex-connectivity too); returns the number of components.
size_t label_components(const Mesh& mesh, std::vector<Index>& component);
size_t count_components(const Mesh& mesh);
size_t count_boundary_loops(const Mesh& mesh);

}  // namespace meshpro
