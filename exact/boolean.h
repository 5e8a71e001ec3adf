#pragma once
// Booleans of solids by their exact arrangement (exact/mesh_arrangement): union, intersection,
// difference.
#include <array>
#include <string>

#include "approx/common/boolean_op.h"
#include "exact/exact_mesh.h"

namespace meshpro::exact {

using meshpro::BooleanOp;

struct BooleanReport {
  // Per operand, the shells that faced inwards and were turned outwards (see prepare_solid).
  size_t turned_shells_first = 0, turned_shells_second = 0;
  bool non_manifold_result = false;  // the true result touches itself along edges or at vertices
  size_t split_elements = 0;         // then: vertex copies made so the mesh stays valid
  // Per operand: whether it encloses any volume. One whose faces all cancel (each with a reversed
  // copy: its winding number is zero everywhere) contributes nothing to the result.
  std::array<bool, 2> operand_encloses_volume{true, true};
  struct Arrangement {
    size_t cut_faces = 0, constructed_points = 0, coplanar_groups = 0, components = 0;
    size_t meeting_pairs = 0;  // pairs of faces of area that cross, touch or overlap
  } arrangement;               // what the exact work cost: see exact/mesh_arrangement.h
};

// The precondition of the exact path, checked on one operand: fanned into triangles, and closed
// in the winding sense (every edge, coincident points welded, used as often one way as the
// other). It may cross itself, hold several shells and be non-manifold. Its shells are oriented by
// nesting (orient_shell_groups: a group of shells whose boxes overlap that faces inwards overall is
// turned, and `turned_shells` says how many shells that was). `op` and `operand` name it in the
// PreconditionError thrown otherwise.
void prepare_solid(ExactMesh& mesh, const std::string& op, const std::string& operand, size_t* turned_shells = nullptr);

// Whether every edge of the mesh, coincident points welded, is used as often one way as the other:
// what prepare_solid requires.
bool closed_in_winding_sense(const ExactMesh& mesh);

// Whether a double mesh is a solid the booleans and -fixintersections read as it is, with nothing
// to prepare: a closed mesh of triangles (each edge used once each way) facing out (its volume's
// sign decided exactly), or empty.
bool is_closed_outward_triangle_mesh(const Mesh& mesh);

// One operand of checked_boolean: prepare_solid's arguments.
struct SolidOperand {
  ExactMesh* mesh;
  std::string name;
  size_t turned_shells = 0;  // set by checked_boolean
};

// prepare_solid on both operands, in order (the first failure is the error thrown), then
// `boolean` (first = first OP second), as the pipeline runs a boolean.
void checked_boolean(SolidOperand& first, SolidOperand& second, BooleanOp op, BooleanReport* report = nullptr);

// Replaces `a` by a OP b, both prepared by prepare_solid, through their exact arrangement: the
// solid is where the winding numbers say (union: inside either; intersection: inside both;
// difference: inside a and not b), so operands that cross themselves or nest shells have one
// meaning. The result is closed, free of self-intersections and outward-oriented; where it is
// non-manifold (solids touching at a vertex or along an edge) the touching vertices are duplicated
// and the report says so; along an edge the faces are paired radially, each with its neighbour
// across the inside. A result whose faces at an edge cannot be paired so is refused with
// PreconditionError.
void boolean(ExactMesh& a, const ExactMesh& b, BooleanOp op, BooleanReport* report = nullptr);

// a OP b as `boolean` gives it, for two double meshes that is_closed_outward_triangle_mesh accepts,
// read in place: neither is copied, and no point of theirs is made exact.
ExactMesh boolean_of_doubles(const Mesh& a, const Mesh& b, BooleanOp op, BooleanReport* report = nullptr);

}  // namespace meshpro::exact
