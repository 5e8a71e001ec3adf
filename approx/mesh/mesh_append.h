#pragma once
// Adding one mesh to another (the surface operations add theirs to the working mesh).
#include "approx/mesh/mesh.h"

namespace meshpro {

// Appends `addition` to `mesh`. Points that coincide exactly are welded by the mesh builder, as
// for any input.
void append_mesh(Mesh& mesh, const Mesh& addition, BuildReport* repairs = nullptr);

}  // namespace meshpro
