#include "exact/self_intersection_removal.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/repair_self_intersections.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "approx/common/errors.h"
#include "approx/common/progress.h"
#include "exact/exact_mesh_impl.h"
#include "exact/mesh_arrangement.h"

namespace meshpro::exact {

namespace PMP = CGAL::Polygon_mesh_processing;

bool self_intersects(SurfaceMesh mesh) {
  fan_triangulate(mesh);
  try {
    return PMP::does_self_intersect(mesh);
  } catch (const std::exception&) {
    return true;  // CGAL gives up on some degenerate faces: not known to be free of crossings
  }
}

bool remove_self_intersections(SurfaceMesh& mesh) {
  fan_triangulate(mesh);
  // CGAL's autorefinement needs proper triangles (on zero-area ones it runs for minutes).
  if (const size_t left = remove_degenerate_triangles(mesh); left > 0)
    throw PreconditionError(
        "-fixintersections: " + std::to_string(left) +
        " zero-area faces could not be removed, and self-intersection removal needs proper triangles");
  const bool all_removed = PMP::experimental::autorefine_and_remove_self_intersections(mesh);
  mesh.collect_garbage();
  return all_removed;
}

namespace {
// CGAL's local repair, for what autorefinement cannot cut: the faces around each intersection are
// removed and the holes refilled and smoothed until nothing crosses. It constructs in doubles (the
// refilling solves for smooth patches), so it runs on the rounded mesh; the result is accepted
// only if the exact predicates find no crossing in it and it is closed when the input was.
// Returns whether it succeeded; `mesh` is replaced only then, `failure` says why not otherwise.
bool repair_by_refilling(SurfaceMesh& mesh, size_t& replaced_faces, std::string& failure) {
  failure = "removing and refilling the crossing regions failed too";
  using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
  using DoubleMesh = CGAL::Surface_mesh<Epick::Point_3>;
  DoubleMesh doubles;
  std::vector<DoubleMesh::Vertex_index> vertex(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
  for (auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    vertex[v] = doubles.add_vertex({round_coordinate(p.x()), round_coordinate(p.y()), round_coordinate(p.z())});
  }
  for (auto f : mesh.faces()) {
    std::vector<DoubleMesh::Vertex_index> corners;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) corners.push_back(vertex[v]);
    if (doubles.add_face(corners) == DoubleMesh::null_face()) return false;
  }
  // Refilling replaces the crossing regions; when they are most of the mesh, no shape would be
  // left to keep (and CGAL's repair spends many seconds failing).
  std::vector<std::pair<DoubleMesh::Face_index, DoubleMesh::Face_index>> pairs;
  PMP::self_intersections(doubles, std::back_inserter(pairs));
  std::vector<char> crossing(doubles.number_of_faces(), 0);
  for (const auto& [f, g] : pairs) crossing[f] = crossing[g] = 1;
  const size_t crossing_faces = std::count(crossing.begin(), crossing.end(), 1);
  if (crossing_faces * 4 > doubles.number_of_faces()) {
    failure = std::to_string(crossing_faces) + " of its " + std::to_string(doubles.number_of_faces()) +
              " faces cross others, too many to remove and refill";
    return false;
  }
  const bool was_closed = CGAL::is_closed(doubles);
  const size_t faces_before = doubles.number_of_faces();
  try {
    if (!PMP::experimental::remove_self_intersections(doubles)) return false;
  } catch (const std::exception&) {
    return false;  // a precondition of CGAL's repair (checked in debug builds) failed
  }
  doubles.collect_garbage();
  if (doubles.is_empty() || PMP::does_self_intersect(doubles) || (was_closed && !CGAL::is_closed(doubles)))
    return false;
  replaced_faces = faces_before > doubles.number_of_faces() ? faces_before - doubles.number_of_faces() : 0;
  SurfaceMesh exact_mesh;
  std::vector<SurfaceMesh::Vertex_index> back(doubles.number_of_vertices());
  for (auto v : doubles.vertices()) {
    const auto& p = doubles.point(v);
    back[v] = exact_mesh.add_vertex(Point(p.x(), p.y(), p.z()));
  }
  for (auto f : doubles.faces()) {
    std::vector<SurfaceMesh::Vertex_index> corners;
    for (auto v : CGAL::vertices_around_face(doubles.halfedge(f), doubles)) corners.push_back(back[v]);
    exact_mesh.add_face(corners);
  }
  mesh = std::move(exact_mesh);
  return true;
}
}  // namespace

namespace {
// --- CGAL's cutting in a child process, under a time limit ---
// CGAL 5.5's autorefinement does not terminate on some inputs (open pieces crossing one another
// spent minutes in its output builder) and can crash on others; neither may take meshpro down or
// hang it. The work runs in a forked child, which sends the mesh back exactly (doubles where a
// point is one, rationals where it was constructed); the parent shows progress and gives up at
// the limit.

// Seconds the cutting may take: 10 s, and 50 us more per face (60 s for a million faces).
double cutting_time_limit(const SurfaceMesh& mesh) {
  if (const char* text = std::getenv("MESHPRO_CUT_SECONDS")) return std::atof(text);  // for tests
  return 10 + 5e-5 * static_cast<double>(mesh.number_of_faces());
}

std::string serialize(const SurfaceMesh& mesh) {
  std::ostringstream out;
  out << mesh.number_of_vertices() << " " << mesh.number_of_faces() << "\n";
  std::vector<size_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
  size_t next = 0;
  char text[128];
  for (auto v : mesh.vertices()) {
    index[v] = next++;
    std::array<double, 3> xyz;
    const Point& p = mesh.point(v);
    if (known_doubles(p, xyz)) {
      std::snprintf(text, sizeof text, "d %a %a %a\n", xyz[0], xyz[1], xyz[2]);
      out << text;
    } else {
      out << "q " << CGAL::exact(p.x()) << " " << CGAL::exact(p.y()) << " " << CGAL::exact(p.z()) << "\n";
    }
  }
  for (auto f : mesh.faces()) {
    out << mesh.degree(f);
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) out << " " << index[v];
    out << "\n";
  }
  return out.str();
}

bool deserialize(std::istream& in, SurfaceMesh& mesh) {
  size_t vertices = 0, faces = 0;
  if (!(in >> vertices >> faces)) return false;
  SurfaceMesh out;
  std::vector<SurfaceMesh::Vertex_index> handle(vertices);
  for (size_t k = 0; k < vertices; ++k) {
    std::string kind, c[3];
    if (!(in >> kind >> c[0] >> c[1] >> c[2])) return false;
    if (kind == "d") {
      handle[k] = out.add_vertex(Point(std::strtod(c[0].c_str(), nullptr), std::strtod(c[1].c_str(), nullptr),
                                       std::strtod(c[2].c_str(), nullptr)));
    } else {
      Rational r[3];
      for (int i = 0; i < 3; ++i)
        if (!(std::istringstream(c[i]) >> r[i])) return false;
      handle[k] = out.add_vertex(Point(Kernel::FT(r[0]), Kernel::FT(r[1]), Kernel::FT(r[2])));
    }
  }
  std::vector<SurfaceMesh::Vertex_index> corners;
  for (size_t f = 0; f < faces; ++f) {
    size_t degree = 0;
    if (!(in >> degree)) return false;
    corners.resize(degree);
    for (auto& v : corners) {
      size_t i = 0;
      if (!(in >> i) || i >= vertices) return false;
      v = handle[i];
    }
    if (out.add_face(corners) == SurfaceMesh::null_face()) return false;
  }
  mesh = std::move(out);
  return true;
}

bool write_all(int fd, const std::string& data) {
  for (size_t done = 0; done < data.size();) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

// Runs work(mesh) in a child. Returns its result and replaces `mesh` by the child's mesh; rethrows
// a PreconditionError the work threw, and throws std::runtime_error (what CGAL would have thrown)
// for any other exception; throws PreconditionError when the child crashed or ran out of time.
bool run_bounded(SurfaceMesh& mesh, const std::string& what, const std::function<bool(SurfaceMesh&)>& work) {
  const double limit = cutting_time_limit(mesh);
  int fds[2];
  if (::pipe(fds) != 0) return work(mesh);  // no pipe to be had: run it here
  std::fflush(nullptr);
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return work(mesh);
  }
  if (child == 0) {
    ::close(fds[0]);
    std::string message;
    try {
      const bool result = work(mesh);
      message = std::string("OK ") + (result ? "1" : "0") + "\n" + serialize(mesh);
    } catch (const PreconditionError& e) {
      message = "PRE " + one_line(e.what()) + "\n";
    } catch (const std::exception& e) {
      message = "EXC " + one_line(e.what()) + "\n";
    }
    ::_exit(write_all(fds[1], message) ? 0 : 1);
  }
  ::close(fds[1]);
  std::string data;
  {
    Progress progress("-fixintersections: " + what);
    const auto start = std::chrono::steady_clock::now();
    char buffer[1 << 16];
    for (;;) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (elapsed > limit) {
        ::kill(child, SIGKILL);
        ::waitpid(child, nullptr, 0);
        ::close(fds[0]);
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, "%.0f s", limit);
        throw PreconditionError("-fixintersections: CGAL's " + what + " did not finish within " + seconds +
                                " (it does not terminate on some inputs, such as open pieces crossing one another)");
      }
      progress.update(elapsed / limit);
      pollfd ready{fds[0], POLLIN, 0};
      if (::poll(&ready, 1, 200) <= 0) continue;
      const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
      if (n > 0)
        data.append(buffer, static_cast<size_t>(n));
      else if (n == 0 || errno != EINTR)
        break;
    }
  }
  ::close(fds[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  std::istringstream in(data);
  std::string kind;
  in >> kind;
  if (kind == "PRE" || kind == "EXC") {
    std::string message;
    std::getline(in >> std::ws, message);
    if (kind == "PRE") throw PreconditionError(message);
    throw std::runtime_error(message);
  }
  int result = 0;
  if (kind != "OK" || !(in >> result) || !deserialize(in, mesh)) {
    const std::string how =
        WIFSIGNALED(status) ? "was killed by signal " + std::to_string(WTERMSIG(status)) : "ended without a result";
    throw PreconditionError("-fixintersections: CGAL's " + what + " " + how + " (a defect of CGAL 5.5 on this input)");
  }
  return result == 1;
}

// Whether a face that crosses another has a corner where two distinct vertices sit at one point (a
// seam cut open, copies of a split non-manifold vertex). CGAL's autorefinement treats the faces
// there as crossing and, in this version, can crash on them (a segmentation fault).
bool crosses_at_coincident_vertices(const SurfaceMesh& mesh) {
  PointMap<int> copies;
  for (auto v : mesh.vertices()) ++copies[mesh.point(v)];
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
  PMP::self_intersections(mesh, std::back_inserter(pairs));
  for (const auto& pair : pairs)
    for (const auto f : {pair.first, pair.second})
      for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        if (copies[mesh.point(v)] > 1) return true;
  return false;
}
}  // namespace

namespace {
// The self-union of a mesh closed in the winding sense and facing out: where its winding number
// is positive, exact everywhere, triple points and coplanar overlaps included. With
// `unless_nothing_meets`, a mesh no two faces of which meet is left as it is, and false returned.
bool take_self_union(ExactMesh& mesh, ArrangementOperand operand, SelfIntersectionReport& report,
                     bool unless_nothing_meets = false) {
  ArrangementSolid solid = select_cells({operand}, CellSelection::Inside, &report.arrangement, unless_nothing_meets);
  if (unless_nothing_meets && report.arrangement.meeting_pairs == 0) return false;
  const size_t faces = operand.mesh ? operand.mesh->num_faces() : operand.surface->number_of_faces();
  // An empty self-union of faces is no answer a user wants written: a double-sided export.
  if (faces > 0 && !solid.encloses_volume[0]) throw PreconditionError(encloses_no_volume_refusal());
  report.split_elements = set_selected_surface(mesh, solid);
  report.self_union = true;
  return true;
}
}  // namespace

std::string encloses_no_volume_refusal() {
  return "-fixintersections: every face has a reversed copy, so the mesh encloses no volume (its winding number is "
         "zero everywhere); deleting one side's faces in a modeller keeps one sheet";
}

SelfIntersectionReport fix_self_intersections(ExactMesh& mesh, bool cancel_reversed_copies) {
  SelfIntersectionReport report;
  // A closed double triangle mesh facing out is read as it is: its self-union is cut from its
  // doubles, making exact points only where faces cross, and when no two faces meet (found on the
  // doubles too) the mesh is left as it is.
  if (const auto& form = mesh.impl().doubles;
      form && form->exact_points.empty() && is_closed_outward_triangle_mesh(form->mesh)) {
    if (!mesh.free_of_self_intersections)
      take_self_union(mesh, &*form, report, /*unless_nothing_meets=*/!cancel_reversed_copies);
    mesh.free_of_self_intersections = true;
    return report;
  }
  SurfaceMesh& surface = mesh.impl().surface();
  const SurfaceMesh input = surface;
  fan_triangulate(surface);
  if (mesh.free_of_self_intersections || (!cancel_reversed_copies && !PMP::does_self_intersect(surface))) {
    surface = input;  // nothing to cut: the mesh passes through untouched
    mesh.free_of_self_intersections = true;
    return report;
  }
  OpenEdge open;
  if (!find_open_edge({&surface}, open)) {
    // Closed in the winding sense: the self-union of its arrangement (where the winding number is
    // positive), exact everywhere, triple points and coplanar overlaps included.
    report.turned_shells = orient_shell_groups(surface);
    try {
      take_self_union(mesh, &surface, report);
    } catch (...) {
      mesh.impl().set_surface(input);
      throw;
    }
    return report;
  }
  std::string refusal;
  try {
    if (crosses_at_coincident_vertices(surface))
      throw PreconditionError(
          "-fixintersections: the mesh has distinct vertices at the same point (seams, or copies "
          "of split non-manifold vertices) where it crosses itself, which CGAL's autorefinement "
          "cannot cut; -fixcracks can weld them first, or -voxelremesh h makes a watertight copy without crossings");
    if (run_bounded(surface, "autorefinement", [](SurfaceMesh& m) { return remove_self_intersections(m); })) {
      mesh.free_of_self_intersections = true;
      return report;
    }
    refusal =
        "some self-intersections could not be removed (the faces meet in a configuration that leaves no outer surface)";
  } catch (const PreconditionError&) {
    surface = input;
    throw;
  } catch (const std::exception& e) {
    // CGAL throws when three faces meet at one intersection point, or an intersection edge would
    // have more than two faces.
    refusal = std::string("CGAL's autorefinement cannot cut these intersections (") + e.what() +
              ": three or more faces meet at one intersection point or edge)";
  }
  surface = input;
  fan_triangulate(surface);
  // Zero-area faces were removable (remove_self_intersections got past them); CGAL's repair
  // requires that, unchecked in release builds.
  remove_degenerate_triangles(surface);
  std::string failure;
  const size_t faces_before = surface.number_of_faces();
  bool refilled = false;
  try {
    refilled = run_bounded(surface, "local repair", [](SurfaceMesh& m) {
      size_t replaced = 0;
      std::string why;
      if (!repair_by_refilling(m, replaced, why)) throw PreconditionError(why);
      return true;
    });
  } catch (const PreconditionError& e) {
    failure = e.what();
    const std::string prefix = "-fixintersections: ";
    if (failure.rfind(prefix, 0) == 0) failure.erase(0, prefix.size());
  }
  if (refilled)
    report.refilled_faces = faces_before > surface.number_of_faces() ? faces_before - surface.number_of_faces() : 0;
  if (!refilled) {
    surface = input;
    throw PreconditionError("-fixintersections: " + refusal + ", and " + failure +
                            "; -voxelremesh h makes a watertight copy without crossings");
  }
  report.refilled = true;
  report.why_refilled = refusal;
  mesh.free_of_self_intersections = true;
  return report;
}

std::optional<ExactMesh> self_union_of_doubles(const Mesh& mesh, SelfIntersectionReport* report) {
  SelfIntersectionReport r;
  ExactMesh result;
  const bool cut = take_self_union(result, &mesh, r, /*unless_nothing_meets=*/true);
  if (report) *report = r;
  if (!cut) return std::nullopt;
  return result;
}

}  // namespace meshpro::exact
