#pragma once
// What the exact tests share: a double mesh made an exact solid as the booleans take it, and a
// boolean of two solids as a new mesh.
#include "approx/common/boolean_op.h"
#include "exact/boolean.h"
#include "exact/exact_mesh.h"

namespace meshpro::exact::testing {

inline ExactMesh solid(const Mesh& m) {
  ExactMesh e(m);
  prepare_solid(e, "-test", "operand");
  return e;
}

inline ExactMesh compute(const ExactMesh& a, const ExactMesh& b, BooleanOp op) {
  ExactMesh r = a;
  boolean(r, b, op);
  return r;
}

}  // namespace meshpro::exact::testing
