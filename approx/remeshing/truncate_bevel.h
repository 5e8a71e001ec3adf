#pragma once
// Erosion of polyhedra: -truncate and -bevel.
//
// Both cut with the original geometry only: corner points lie t of the way along the edges, so
// every original face keeps its plane. Vertex caps are planar whenever the points t along a
// vertex's edges are coplanar: always for vertices of valence 3, and for the regular and
// vertex-transitive solids (the platonic solids among them); on other meshes a cap of valence
// four or more may be slightly non-planar.
#include "approx/mesh/mesh.h"

namespace meshpro {

// Cuts off every vertex corner t (0 to 0.5) of the way along its edges; each original k-gon
// becomes a 2k-gon (a k-gon at t = 0.5, where the cuts meet) and each vertex of valence n an n-gon.
// Throws std::invalid_argument for t outside [0, 0.5].
void truncate(Mesh& mesh, double t, BuildReport* repairs = nullptr);

// Truncates by t, then replaces every original edge by a new quad: each truncated face (a 2k-gon)
// shrinks toward its centroid by the fraction t, and the gaps become edge quads (trapezoids,
// planar) and vertex caps with two corners per incident face. A cube gives 48 vertices, 72 edges
// and 26 faces (6 octagons, 12 squares, 8 hexagons).
// Throws std::invalid_argument for t outside (0, 0.5].
void bevel(Mesh& mesh, double t, BuildReport* repairs = nullptr);

}  // namespace meshpro
