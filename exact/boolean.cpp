#include "exact/boolean.h"

#include <CGAL/Polygon_mesh_processing/orientation.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "approx/analysis/components.h"
#include "approx/common/errors.h"
#include "approx/mesh/bounding_box.h"
#include "approx/mesh/disjoint_sets.h"
#include "approx/mesh/overlapping_boxes.h"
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

namespace {
// Groups the shells whose boxes overlap or touch; shell_of_face is renumbered in place into groups.
size_t group_shells_by_box(const std::vector<BoundingBox>& boxes, std::vector<Index>& shell_of_face) {
  const size_t shells = boxes.size();
  if (shells < 2) return shells;
  DisjointSets sets(shells);
  const Vec3 origin = boxes[0].min;
  std::vector<std::vector<std::pair<size_t, size_t>>> found;
  found.reserve(2);  // one per thread; the references handed out must stay valid
  for_each_overlapping_box_pair(
      shells, [&](size_t i) { return float_box(boxes[i].min, boxes[i].max, origin); },
      [&] {
        auto* out = &found.emplace_back();
        return [out](size_t i, size_t j) { out->emplace_back(i, j); };
      });
  for (const auto& pairs : found)
    for (const auto& [i, j] : pairs) sets.unite(static_cast<Index>(i), static_cast<Index>(j));
  std::vector<Index> group(shells, kInvalid);
  size_t groups = 0;
  for (Index s = 0; s < shells; ++s) {
    Index& root = group[sets.find(s)];
    if (root == kInvalid) root = static_cast<Index>(groups++);
    group[s] = root;
  }
  for (Index& f : shell_of_face)
    if (f != kInvalid) f = group[f];
  return groups;
}

// A double mesh's shells (label_components), grouped by their boxes; returns the number of groups.
size_t shell_groups(const Mesh& mesh, std::vector<Index>& group_of_face) {
  const size_t shells = label_components(mesh, group_of_face);
  std::vector<BoundingBox> boxes(shells);
  for (Index f = 0; f < mesh.num_faces(); ++f)
    mesh.for_each_face_halfedge(f, [&](Index h) { boxes[group_of_face[f]].add(mesh.position(mesh.to_vertex(h))); });
  return group_shells_by_box(boxes, group_of_face);
}
}  // namespace

size_t label_shells(const SurfaceMesh& mesh, std::vector<Index>& shell_of_face) {
  // Faces joined across their edges, as label_components joins a double mesh's.
  const size_t slots = mesh.number_of_faces() + mesh.number_of_removed_faces();
  DisjointSets sets(slots);
  for (auto h : mesh.halfedges())
    if (!mesh.is_border(h) && !mesh.is_border(mesh.opposite(h)))
      sets.unite(static_cast<Index>(mesh.face(h)), static_cast<Index>(mesh.face(mesh.opposite(h))));
  shell_of_face.assign(slots, kInvalid);
  std::vector<Index> shell_of_root(slots, kInvalid);
  size_t shells = 0;
  for (auto f : mesh.faces()) {
    Index& shell = shell_of_root[sets.find(static_cast<Index>(f))];
    if (shell == kInvalid) shell = static_cast<Index>(shells++);
    shell_of_face[f] = shell;
  }
  return shells;
}

namespace {
// Each shell's box, from its points' interval approximations (so that a constructed point's box
// holds it).
std::vector<BoundingBox> shell_boxes(const SurfaceMesh& mesh, const std::vector<Index>& shell_of_face, size_t shells) {
  std::vector<BoundingBox> boxes(shells);
  for (auto f : mesh.faces())
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      const auto& a = mesh.point(v).approx();
      boxes[shell_of_face[f]].add({a.x().inf(), a.y().inf(), a.z().inf()});
      boxes[shell_of_face[f]].add({a.x().sup(), a.y().sup(), a.z().sup()});
    }
  return boxes;
}
}  // namespace

size_t orient_shell_groups(SurfaceMesh& mesh) {
  std::vector<Index> shell_of_face;
  const size_t shells = label_shells(mesh, shell_of_face);
  std::vector<Index> group_of_face = shell_of_face;
  const size_t groups = group_shells_by_box(shell_boxes(mesh, shell_of_face, shells), group_of_face);
  const std::vector<int> signs = volume_signs(mesh, group_of_face, groups);
  std::vector<SurfaceMesh::Face_index> inward;
  std::vector<char> turned(shells, 0);
  for (auto f : mesh.faces())
    if (signs[group_of_face[f]] < 0) inward.push_back(f), turned[shell_of_face[f]] = 1;
  if (!inward.empty()) PMP::reverse_face_orientations(inward, mesh);
  return static_cast<size_t>(std::count(turned.begin(), turned.end(), 1));
}

bool is_closed_outward_triangle_mesh(const Mesh& mesh) {
  if (!mesh.is_closed()) return false;
  for (Index f = 0; f < mesh.num_faces(); ++f)
    if (!mesh.is_deleted_face(f) && mesh.face_degree(f) != 3) return false;
  if (mesh.num_faces() == 0) return true;
  // Every group of shells faces out: an inside-out shell beside the others is turned first.
  std::vector<Index> group_of_face;
  const size_t groups = shell_groups(mesh, group_of_face);
  const std::vector<int> signs = volume_signs(mesh, group_of_face, groups);
  return std::all_of(signs.begin(), signs.end(), [](int sign) { return sign > 0; });
}

void prepare_solid(ExactMesh& exact_mesh, const std::string& op, const std::string& operand, size_t* turned_shells) {
  if (turned_shells) *turned_shells = 0;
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
  // A shell facing in bounds the outside; meshpro's solids face out. Shells that cross or nest
  // keep their orientations relative to one another (a reversed inner shell is a cavity); a group
  // of them that faces in overall, or a shell apart from the others that does, is turned.
  const size_t turned = orient_shell_groups(mesh);
  if (turned_shells) *turned_shells = turned;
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
    prepare_solid(*operand->mesh, name, operand->name, &operand->turned_shells);
  BooleanReport r;
  boolean(*first.mesh, *second.mesh, op, &r);
  r.turned_shells_first = first.turned_shells;
  r.turned_shells_second = second.turned_shells;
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
