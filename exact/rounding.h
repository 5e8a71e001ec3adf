#pragma once
// From an exact result to doubles without losing the solid: iterative snap rounding on meshpro's own
// arrangement, and the check that what is written is the solid the exact algorithm computed.
//
// Each constructed point is rounded to its nearest doubles. Where a rounded face now crosses a face
// its exact self did not cross, or has become zero-area, the rounded mesh goes through the exact
// arrangement again (its self-union: the same cells, cut where the rounded faces now meet), and the
// points that makes are rounded in turn, until nothing new meets. Every pass moves each new point by
// at most half a unit in the last place of each coordinate. The volume this can move is bounded
// (docs/exact.md derives it), and the result is checked against that bound shell by shell.
#include <string>
#include <vector>

#include "approx/mesh/mesh.h"
#include "exact/exact_mesh.h"

namespace meshpro::exact {

struct RoundingReport {
  size_t rounded_points = 0;                 // constructed points rounded to doubles, over every pass
  size_t passes = 0;                         // roundings made (1 when the first broke nothing)
  size_t zero_area_faces = 0;                // faces a pass made zero-area, over every pass
  size_t crossing_pairs = 0;                 // face pairs a pass made cross, over every pass
  size_t rerounded_vertices = 0;             // results that are not solids: vertices rounded the other way
  size_t shells = 0;                         // of the rounded result, when it is a closed solid
  bool volume_checked = false;               // the volume (shell by shell) was checked against the bound
  double volume_bound = 0;                   // proven bound on how far rounding may move the volume
  double volume_change = 0;                  // how far it moved, exactly, rounded to a double
  std::vector<std::string> vanished_shells;  // one line each: a shell thinner than the rounding
  std::string summary() const;               // "" when rounding changed nothing
};

// Rounds every coordinate to a double. A result that is a closed solid free of crossings (the
// booleans', -fixintersections', -cropcap's) is snap-rounded: rounded faces that meet are cut again
// exactly and rounded, until no face is zero-area and none crosses another; then each shell of the
// rounded result is matched to a shell of the exact one, and its volume is checked to lie within
// the bound of the exact shell's. Any other result (open, or crossing itself as its input did) gets
// the other double bracketing a coordinate where that mends what rounding broke. What cannot be
// rounded so, or fails the check, throws PreconditionError naming `op`: another solid is never
// returned.
Mesh round_to_mesh(const ExactMesh& mesh, const std::string& op, RoundingReport* report = nullptr);
// The same, taking the mesh: a result whose rounding broke nothing is moved out, not copied, which
// leaves the mesh empty.
Mesh round_to_mesh(ExactMesh&& mesh, const std::string& op, RoundingReport* report = nullptr);

// What the final check found when the rounded mesh is the same solid.
struct SolidComparison {
  size_t exact_shells = 0, rounded_shells = 0;
  double volume_change = 0;                  // rounded total minus exact total, rounded to a double
  std::vector<std::string> vanished_shells;  // exact shells no rounded shell matches, each within the bound
};

// The final check of a rounding, on the whole mesh: `rounded` (closed) is the same solid as `exact`
// (closed) when each of its shells matches exactly one shell of `exact` (through the points they
// share, as rounded), every exact shell either has rounded shells whose total volume is within
// `volume_bound` of its own or vanished with a volume within it, and the total volume is within it
// too. Volumes are summed exactly. Throws PreconditionError naming `op` and what failed otherwise.
SolidComparison check_same_solid(const ExactMesh& exact, const Mesh& rounded, double volume_bound,
                                 const std::string& op);

}  // namespace meshpro::exact
