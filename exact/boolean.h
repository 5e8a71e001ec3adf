#pragma once
// Booleans of solids by exact corefinement (CGAL's exact kernel): union, intersection, difference.
#include <string>

#include "approx/common/boolean_op.h"
#include "exact/exact_mesh.h"

namespace meshpro::exact {

using meshpro::BooleanOp;

struct BooleanReport {
  bool reoriented_first = false;  // an operand whose faces pointed inwards, turned outwards
  bool reoriented_second = false;
  bool non_manifold_result = false;  // the true result touches itself along edges or at vertices
  size_t split_elements = 0;         // then: vertex copies made so the mesh stays valid
};

// The precondition of the exact path, checked on one operand: triangulated (fanned), closed, free
// of self-intersections and bounding a volume; an operand that is only inside-out is reoriented.
// `op` and `operand` name them in the PreconditionError thrown otherwise. `doubles`, when given,
// is the double mesh `mesh` was made from, on which intersections are tested faster.
void prepare_solid(ExactMesh& mesh, const std::string& op, const std::string& operand, bool* reoriented = nullptr,
                   const Mesh* doubles = nullptr);

// One operand of checked_boolean: prepare_solid's arguments.
struct SolidOperand {
  ExactMesh* mesh;
  std::string name;
  const Mesh* doubles = nullptr;
  bool reoriented = false;  // set by checked_boolean
};

// prepare_solid on both operands, then `boolean` (first = first OP second), as the pipeline runs
// a boolean. Both operands' closedness and orientation are checked first; the first failure in that
// order is the error thrown. Their searches for self-intersections on the double meshes then run on
// another thread beside the boolean, which on two cores hides most of their time, and the result
// replaces the first operand only once they have found nothing (refused, it holds the same solid,
// perhaps cut along the other's surface). The second operand is consumed: corefined in place.
void checked_boolean(SolidOperand& first, SolidOperand& second, BooleanOp op, BooleanReport* report = nullptr);

// Replaces `a` by a OP b. Both must have passed prepare_solid. The result is closed, free of
// self-intersections and outward-oriented; where the true result is non-manifold (solids touching
// at a vertex or along an edge) the touching vertices are duplicated and the report says so;
// along an edge the faces are paired radially, each with its neighbour across the inside. A result
// whose faces at an edge cannot be paired so (two of them at one angle) is refused with
// PreconditionError.
// `force_general_path` runs the path used for non-manifold results on every input (for tests).
void boolean(ExactMesh& a, const ExactMesh& b, BooleanOp op, BooleanReport* report = nullptr,
             bool force_general_path = false);

}  // namespace meshpro::exact
