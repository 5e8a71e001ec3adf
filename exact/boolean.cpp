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

void prepare_solid(ExactMesh& exact_mesh, const std::string& op, const std::string& operand, bool* reoriented) {
  if (reoriented) *reoriented = false;
  // A closed double mesh of triangles is closed in the winding sense (each edge once each way), and
  // its doubles tell the sign of its volume: nothing to make exact yet, unless it faces in.
  if (const auto& form = exact_mesh.impl().doubles; form && form->exact_points.empty() && form->mesh.is_closed() &&
                                                    exact_mesh.is_triangle_mesh() &&
                                                    (form->mesh.num_faces() == 0 || volume_sign(form->mesh) > 0))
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

void boolean(ExactMesh& a, const ExactMesh& b, BooleanOp op, BooleanReport* report) {
  BooleanReport r;
  const CellSelection keep = op == BooleanOp::Union          ? CellSelection::Union
                             : op == BooleanOp::Intersection ? CellSelection::Intersection
                                                             : CellSelection::Difference;
  // Double forms are read as they are: their input points never become exact kernel points.
  ArrangementSolid solid = select_cells({operand_of(a), operand_of(b)}, keep, &r.arrangement);
  if (std::optional<DoubleForm> form = closed_double_form(solid)) {
    a.impl().set_doubles(std::move(*form));
  } else {
    SurfaceMesh result;
    try {
      r.split_elements = build_solid_mesh(solid, result);
    } catch (const PreconditionError& e) {
      throw PreconditionError(std::string(op_name(op)) + ": " + e.what() + " (the operands touch along an edge)");
    }
    a.impl().set_surface(std::move(result));
  }
  r.non_manifold_result = r.split_elements > 0;
  a.free_of_self_intersections = true;
  if (report) *report = r;
}

}  // namespace meshpro::exact
