#pragma once
// Self-intersection removal with exact constructions: the faces are cut along their mutual
// intersections and the parts the new edge loops pinch off inside the solid are discarded.
#include <cstddef>
#include <optional>
#include <string>

#include "exact/boolean.h"
#include "exact/exact_mesh.h"

namespace meshpro::exact {

struct SelfIntersectionReport {
  // Closed in the winding sense, the mesh became the self-union of its arrangement (exact).
  bool self_union = false;
  size_t split_elements = 0;  // then: vertex copies where the union touches itself
  size_t turned_shells = 0;   // shells that faced inwards, turned first (orient_shell_groups)
  BooleanReport::Arrangement arrangement;
  // The faces could not all be cut exactly, so the crossing regions were removed and refilled
  // (CGAL's local repair, in doubles): the shape changes there.
  bool refilled = false;
  std::string why_refilled;   // why the exact cut was not possible
  size_t refilled_faces = 0;  // net faces the refilling removed
};

// Triangulates (fans) the mesh if needed. A mesh closed in the winding sense (each edge, coincident
// points welded, used as often one way as the other) becomes the self-union of its exact
// arrangement: everywhere its winding number is positive, oriented outward first when it faces in
// overall. An open one has every intersection edge inserted exactly and the inner patches removed
// (CGAL's autorefine_and_remove_self_intersections); where that is impossible (three faces meeting
// at one intersection point, which CGAL 5.5 does not handle), the crossing regions are removed and
// refilled instead, and the report says so. On success the mesh is marked free of
// self-intersections; otherwise PreconditionError, with the mesh unchanged. A closed mesh none of
// whose faces cross is left as it is, unless `cancel_reversed_copies`: then it too becomes its
// self-union, in which a face and a reversed copy of it (sharing its corners, so not crossing)
// cancel.
SelfIntersectionReport fix_self_intersections(ExactMesh& mesh, bool cancel_reversed_copies = false);

// Why a mesh whose winding number is zero everywhere (every face has a reversed copy) is refused:
// its self-union is empty, and an empty file written as success loses the user's model.
std::string encloses_no_volume_refusal();

// The self-union that fix_self_intersections gives a double mesh is_closed_outward_triangle_mesh
// accepts, read in place: the mesh is not copied, and no point of its is made exact. nullopt when
// no two of its faces of area meet (report->arrangement.meeting_pairs == 0, as many as
// count_self_intersections counts): the mesh is then its own self-union.
std::optional<ExactMesh> self_union_of_doubles(const Mesh& mesh, SelfIntersectionReport* report = nullptr);
}  // namespace meshpro::exact
