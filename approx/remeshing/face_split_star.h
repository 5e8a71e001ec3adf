#pragma once
// -splitfaces and -starfaces: every face replaced by smaller ones, connectivity rebuilt.
#include "approx/mesh/mesh.h"

namespace meshpro {

// Every k-gon becomes k + 1 faces: the k-gon of its edge midpoints and a triangle at each corner.
void split_faces(Mesh& mesh, BuildReport* repairs = nullptr);

// Every face becomes a fan of triangles around its centroid, the centroid moved along the face
// normal by factor x the face's average edge length.
void star_faces(Mesh& mesh, double factor, BuildReport* repairs = nullptr);

}  // namespace meshpro
