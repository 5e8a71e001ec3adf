#pragma once
// Hole filling: every boundary loop is closed with a triangulated patch, refined to the density of
// its surroundings and faired (Liepa 2003, CGAL's triangulate_refine_and_fair_hole), then remeshed
// isotropically at the rim's edge length for well-shaped triangles (the rim is kept). Predicates
// are exact (CGAL's Epick kernel); the patch's new points are constructed in double precision,
// as fairing solves a linear system.
#include <cstddef>
#include <functional>
#include <string>

#include "approx/mesh/mesh.h"

namespace meshpro::exact {

struct HoleFillingReport {
  size_t holes = 0;
  size_t faces_added = 0;
  size_t vertices_added = 0;
  size_t planar = 0;        // planar rims: patched in their plane, not faired
  size_t not_faired = 0;    // non-planar patches not faired (the solve failed, or faired patches crossed)
  size_t extra_rounds = 0;  // fills of the smaller loops that rebuilding the first patches opened
  size_t reshaped = 0;      // patches made in another shape because the first crossed the mesh
  size_t cut_holes = 0;     // holes whose every patch shape crossed: the filled mesh was cut (self-union)
};

// Where a hole's patch crossed and what was done about it, one line each, for -v.
using HoleNotes = std::function<void(const std::string&)>;

// Fills every hole; the result is closed and no patch face crosses a face (checked exactly, the
// patches against the mesh and one another): when loops remain after four rounds, throws
// PreconditionError and leaves the mesh as it was. A hole whose patch crosses is made again in the
// next shape (smooth, refined without fairing, minimal-area, fitted-plane Delaunay); where every
// shape crosses, the filled mesh becomes its exact self-union (cut along the crossings, the
// mesh's own crossings too), or, failing that, PreconditionError names the holes. Only the holes' surroundings are
// converted, and the patches are added in place (every input face and vertex keeps its index), so the cost follows the
// holes, not the mesh; patches that meet the mesh where it has no border to take go through the repairing build
// instead. A planar rim gets a planar patch (triangulated and refined, not faired). Holes with islands fill each loop
// on its own.
HoleFillingReport fill_holes(Mesh& mesh, const HoleNotes& note = {});

}  // namespace meshpro::exact
