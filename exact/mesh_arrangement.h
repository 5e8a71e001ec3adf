#pragma once
// Solids from the arrangement of closed triangle surfaces, by winding numbers (Zhou, Grinspun,
// Zorin and Jacobson 2016, "Mesh Arrangements for Solid Geometry"), for the translation units of
// exact/ only. Every face is cut exactly where it meets another face, of its own operand or the
// other's; each cell of space between the pieces gets each operand's winding number; the result is
// the surface between the cells a selection keeps and those it drops. So operands may cross
// themselves, hold several shells (a nested shell of the same orientation adds to the solid, a
// reversed one is a cavity), touch, and share coplanar faces. Exact constructions are made only
// where faces meet; every other face passes through as it is.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "exact/boolean.h"
#include "exact/exact_mesh_impl.h"

namespace meshpro::exact {

// Which cells the result bounds, from the winding numbers w0 (first operand) and w1 (second).
enum class CellSelection {
  Union,         // w0 > 0 or w1 > 0
  Intersection,  // w0 > 0 and w1 > 0
  Difference,    // w0 > 0 and w1 <= 0
  Inside,        // w0 > 0, of one operand: its self-union, which -fixintersections computes
};

// cut_faces: input triangles retriangulated along intersections; constructed_points: exact points
// made where faces cross; coplanar_groups: sets of overlapping coplanar triangles triangulated
// together; components: connected pieces of the arrangement, each placed by one exact ray.
using ArrangementReport = BooleanReport::Arrangement;

struct ArrangementSolid {
  std::vector<Vec3> positions;  // every point's doubles: exact for input points, the nearest for the others
  std::vector<std::pair<Index, Point>> exact_points;  // the points that are not doubles, ascending
  std::vector<Index> corners;                         // three a triangle, outward-oriented
  std::vector<Point> points() const;                  // every point, exact
  // Per operand: whether some cell lies inside it (winding number above zero). An operand whose
  // faces all cancel (each with a reversed copy) encloses nothing and adds nothing to any result.
  std::array<bool, 2> encloses_volume{false, false};
};

// An operand of the arrangement: a double mesh with the exact points of its constructed vertices
// (an exact mesh's double form, or a double mesh alone), read as it is (its input points stay
// doubles), or an exact surface.
struct ArrangementOperand {
  ArrangementOperand(const SurfaceMesh* surface_) : surface(surface_) {}
  ArrangementOperand(const DoubleForm* form) : mesh(&form->mesh), exact_points(&form->exact_points) {}
  ArrangementOperand(const Mesh* mesh_) : mesh(mesh_) {}
  const SurfaceMesh* surface = nullptr;
  const Mesh* mesh = nullptr;
  const std::vector<std::pair<Index, Point>>* exact_points = nullptr;  // none when null
};
// The form the exact mesh holds.
ArrangementOperand operand_of(const ExactMesh& mesh);

// The edge that shows an operand is not closed in the winding sense (some edge, its coincident
// points welded, is not used equally often in each direction by the operand's triangles).
struct OpenEdge {
  size_t operand = 0;
  Point from, to;
  int excess = 0;  // uses from -> to minus uses to -> from
};

// The first unbalanced edge of any operand (the operands' triangles, their equal points welded),
// or none. The arrangement needs every operand closed in that sense; manifoldness is not needed.
bool find_open_edge(const std::vector<ArrangementOperand>& operands, OpenEdge& open);

// The surface of the cells `keep` selects, from one operand (Inside) or two (the others), each a
// triangle mesh closed in the winding sense (find_open_edge finds none). The result's triangles
// meet only along shared edges and corners, each edge used once in each direction; it may touch
// itself along edges and at points, which the caller resolves when building a mesh. With
// `stop_when_nothing_meets`, an arrangement in which no two faces of area meet
// (report->meeting_pairs == 0) stops there and gives an empty surface.
ArrangementSolid select_cells(const std::vector<ArrangementOperand>& operands, CellSelection keep,
                              ArrangementReport* report = nullptr, bool stop_when_nothing_meets = false);

// The selected surface as a closed mesh: where it touches itself along an edge (four or more faces
// there) the faces are paired radially, each with its neighbour across the inside, and every point
// gets one copy per fan of faces. Returns how many point copies that made. Throws PreconditionError
// when the faces at an edge cannot be paired so.
size_t build_solid_mesh(const ArrangementSolid& solid, SurfaceMesh& out);

// The selected surface as an exact mesh's double form (input points as their doubles, constructed
// ones exact) when it is a closed manifold: every edge used once each way, one fan per point. So
// the result keeps doubles wherever the operands had them, and its rounding is checked only
// around the constructed points. The solid's points move into the result and its corners are
// freed. nullopt for any other surface, which build_solid_mesh builds, leaving the solid as it was.
std::optional<DoubleForm> closed_double_form(ArrangementSolid& solid);

// Makes `out` the selected surface: its double form when closed_double_form gives one, else the
// exact surface build_solid_mesh builds (whose PreconditionError passes through, `out` unchanged),
// and marks it free of self-intersections. Returns build_solid_mesh's point copies, or 0.
size_t set_selected_surface(ExactMesh& out, ArrangementSolid& solid);

}  // namespace meshpro::exact
