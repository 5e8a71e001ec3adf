#pragma once
// The rounding's volume bound and its checks (exact/rounding.h), for the translation units of
// exact/ only: a rounding in progress, the bound one pass may move the volume by, and the check of
// each shell against it when the connectivity is the exact mesh's.
#include <string>
#include <utility>
#include <vector>

#include "exact/exact_mesh_impl.h"
#include "exact/rounding.h"

namespace meshpro::exact {

// A rounding in progress: a double mesh, vertex for vertex and face for face the exact mesh it came
// from, and the exact points of the vertices rounding may have moved (ascending; every other
// vertex is exactly its doubles). `corresponds` is false when the exact mesh had to be rebuilt to
// fit a double mesh, so that its vertices are not known.
struct Rounding {
  Mesh mesh;
  std::vector<std::pair<Index, Point>> exact_points;
  bool corresponds = true;
};

// Each vertex's exact point where it is not its doubles, else null.
std::vector<const Point*> exact_point_of_vertex(const Rounding& r);
// The faces with a corner rounding may have moved, each once, ascending.
std::vector<Index> faces_around_moved(const Rounding& r);

// Relative slack on bounds evaluated in doubles: a few dozen roundings of 2^-53 each.
constexpr double kBoundSlack = 1 + 1e-10;

// The proven bound on how far the pass `r` moved the volume, of any shell or of the whole solid:
// the volume the faces with a moved corner sweep (docs/exact.md derives it).
double pass_volume_bound(const Rounding& r);

// For a closed `r` whose connectivity is the exact mesh's: each shell's volume change, exact (in
// intervals where they decide), checked against its bound; fills the report's shells, bound and
// change. Throws PreconditionError naming `op` where a shell moved beyond it.
void check_shells_locally(const Rounding& r, const std::string& op, RoundingReport& report);

// "1.5", "2.5e-17": a volume as the checks' messages print it.
std::string volume_text(double v);

}  // namespace meshpro::exact
