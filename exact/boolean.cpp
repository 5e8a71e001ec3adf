#include "exact/boolean.h"

#include <CGAL/Polygon_mesh_processing/orientation.h>

#include <cmath>
#include <cstdio>

#include "approx/common/errors.h"
#include "exact/exact_mesh_impl.h"
#include "exact/mesh_arrangement.h"

namespace meshpro::exact {

namespace PMP = CGAL::Polygon_mesh_processing;

namespace {
const char* op_name(BooleanOp op) {
  switch (op) {
    case BooleanOp::Union:
      return "-union";
    case BooleanOp::Intersection:
      return "-intersect";
    case BooleanOp::Difference:
      return "-subtract";
  }
  return "";
}

std::string point_text(const Point& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.9g %.9g %.9g)", CGAL::to_double(p.x()), CGAL::to_double(p.y()),
                CGAL::to_double(p.z()));
  return text;
}

}  // namespace

bool is_closed_outward_triangle_mesh(const Mesh& mesh) {
  if (!mesh.is_closed()) return false;
  for (Index f = 0; f < mesh.num_faces(); ++f)
    if (!mesh.is_deleted_face(f) && mesh.face_degree(f) != 3) return false;
  return mesh.num_faces() == 0 || volume_sign(mesh) > 0;
}

void prepare_solid(ExactMesh& exact_mesh, const std::string& op, const std::string& operand, bool* reoriented) {
  if (reoriented) *reoriented = false;
  // A closed double mesh of triangles is closed in the winding sense (each edge once each way), and
  // its doubles tell the sign of its volume: nothing to make exact yet, unless it faces in.
  if (const auto& form = exact_mesh.impl().doubles;
      form && form->exact_points.empty() && is_closed_outward_triangle_mesh(form->mesh))
    return;
  const std::string what = op + ": " + operand;
  SurfaceMesh& mesh = exact_mesh.impl().surface();
  fan_triangulate(mesh);
  if (mesh.is_empty()) return;
  OpenEdge open;
  if (find_open_edge({&mesh}, open))
    throw PreconditionError(what + " is not closed (its edge " + point_text(open.from) + " - " + point_text(open.to) +
                            " is used " + std::to_string(std::abs(open.excess)) +
                            (std::abs(open.excess) == 1 ? " time" : " times") +
                            " more one way than the other), so it bounds no volume; close it with -fixcracks or "
                            "-fixholes first");
  // A shell facing in bounds the outside; meshpro's solids face out. Several shells, crossing
  // or nested, keep their orientations relative to one another: a reversed inner shell is a cavity.
  if (volume_sign(mesh) < 0) {
    PMP::reverse_face_orientations(mesh);
    if (reoriented) *reoriented = true;
  }
}

bool closed_in_winding_sense(const ExactMesh& mesh) {
  // Each edge of a closed double mesh is used once each way.
  if (mesh.impl().doubles && mesh.impl().doubles->mesh.is_closed()) return true;
  OpenEdge open;
  return !find_open_edge({&mesh.impl().surface()}, open);
}

void checked_boolean(SolidOperand& first, SolidOperand& second, BooleanOp op, BooleanReport* report) {
  const std::string name = op_name(op);
  for (SolidOperand* operand : {&first, &second})
    prepare_solid(*operand->mesh, name, operand->name, &operand->reoriented);
  BooleanReport r;
  boolean(*first.mesh, *second.mesh, op, &r);
  r.reoriented_first = first.reoriented;
  r.reoriented_second = second.reoriented;
  if (report) *report = r;
}

namespace {
// The arrangement's surface of a OP b into `out`.
void set_boolean_result(ExactMesh& out, const std::vector<ArrangementOperand>& operands, BooleanOp op,
                        BooleanReport* report) {
  BooleanReport r;
  const CellSelection keep = op == BooleanOp::Union          ? CellSelection::Union
                             : op == BooleanOp::Intersection ? CellSelection::Intersection
                                                             : CellSelection::Difference;
  ArrangementSolid solid = select_cells(operands, keep, &r.arrangement);
  r.operand_encloses_volume = solid.encloses_volume;
  try {
    r.split_elements = set_selected_surface(out, solid);
  } catch (const PreconditionError& e) {
    throw PreconditionError(std::string(op_name(op)) + ": " + e.what() + " (the operands touch along an edge)");
  }
  r.non_manifold_result = r.split_elements > 0;
  if (report) *report = r;
}
}  // namespace

void boolean(ExactMesh& a, const ExactMesh& b, BooleanOp op, BooleanReport* report) {
  // Double forms are read as they are: their input points never become exact kernel points.
  set_boolean_result(a, {operand_of(a), operand_of(b)}, op, report);
}

ExactMesh boolean_of_doubles(const Mesh& a, const Mesh& b, BooleanOp op, BooleanReport* report) {
  ExactMesh result;
  set_boolean_result(result, {&a, &b}, op, report);
  return result;
}

}  // namespace meshpro::exact
