#include "cli/registry.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ostream>
#include <sstream>

#include "approx/analysis.h"
#include "approx/crack_fixing.h"
#include "approx/edge_queue.h"
#include "approx/erosion.h"
#include "approx/errors.h"
#include "approx/parametric.h"
#include "approx/procedural.h"
#include "approx/filters.h"
#include "approx/remeshing.h"
#include "approx/simplification.h"
#include "approx/subdivision.h"
#include "approx/transform.h"
#include "approx/warps.h"
#include "cli/info_report.h"
#include "exact/boolean.h"
#include "exact/crop.h"
#include "exact/exact_mesh.h"
#include "exact/hole_filling.h"
#include "exact/self_intersection_removal.h"
#include "exact/self_intersections.h"
#include "voxel/level_set_operations.h"

namespace meshpro::cli {

namespace {
Vec3 vec(const Arguments& a, size_t first) { return {a[first].number, a[first + 1].number, a[first + 2].number}; }

// "x radius" parameters: the radius of the working mesh when the operation is reached.
// A mesh whose points all coincide (or that has none) has radius 0: such a parameter would be 0
// whatever was given, so the operation is refused naming the mesh, not the value.
double times_radius(const Context& c, double value, const std::string& op) {
  const double radius = bounding_box(c.mesh).radius();
  if (!(radius > 0) || !std::isfinite(radius))
    throw PreconditionError("-" + op + ": the working mesh has no extent (radius " + std::to_string(radius) +
                            "), and this operation's lengths are given in units of it");
  return value * radius;
}

// A file parameter as an ordered point list: closed when the file has a face, or when its last
// point repeats its first.
PointList point_list(const Argument& a) {
  PointList list{a.soup->points, a.soup->num_faces() > 0};
  if (list.points.size() > 1 && list.points.front() == list.points.back()) {
    list.points.pop_back();
    list.closed = true;
  }
  return list;
}

int grid_size(const Argument& a, const char* op, const char* name) {
  if (a.number < 1 || a.number > 1e6) throw UsageError(std::string(op) + ": " + name + " must be between 1 and 1000000");
  return static_cast<int>(a.number);
}

void log_repairs(Context& c, const std::string& op, const BuildReport& report) {
  if (c.verbose && c.log && report.any_repair()) *c.log << "meshpro: -" << op << ": " << report.summary() << "\n";
}

void log_line(Context& c, const std::string& op, const std::string& text) {
  if (c.verbose && c.log && !text.empty()) *c.log << "meshpro: -" << op << ": " << text << "\n";
}

void run_crop(Context& c, const Arguments& a, bool cap) {
  const bool from_doubles = !c.exact_mesh;
  exact::ExactMesh& mesh = exact_working_mesh(c);
  // Known to be free of self-intersections, rounding the cut must not create any.
  size_t crossings = 0;
  if (from_doubles) mesh.free_of_self_intersections = (crossings = exact::count_self_intersections(c.mesh)) == 0;
  // A cap needs the cut's loops to be simple curves in the plane; faces that cross each other make
  // loops that cross, and the cap's triangulation of them is not a surface.
  if (cap && !mesh.free_of_self_intersections)
    throw PreconditionError("-cropcap: the mesh intersects itself" +
                            (crossings ? " (" + std::to_string(crossings) + " crossing face pairs)" : std::string()) +
                            ", so the cut's loops can cross and no cap closes them; remove the crossings with "
                            "-fixintersections first, or use -crop");
  exact::CropReport r;
  exact::crop(mesh, a[0].number, a[1].number, a[2].number, a[3].number, cap, &r);
  std::string text = std::to_string(r.clipped_faces) + " faces clipped, " + std::to_string(r.in_plane_kept) +
                     " in-plane faces kept (facing the negative side), " + std::to_string(r.in_plane_dropped) + " dropped";
  if (cap) text += "; cap: " + std::to_string(r.cap_loops) + " loops, " + std::to_string(r.cap_faces) + " triangles";
  log_line(c, cap ? "cropcap" : "crop", text);
}

// Runs a voxel operation on the working mesh. OpenVDB's extraction can emit zero-area faces and
// faces that cross (adaptive merging, surfaces through grid points, pinches): the result must be
// free of both by the exact predicates, or the voxel path extracts it again (see VoxelSettings).
void run_voxel(Context& c, const std::string& op, double voxel_size_factor,
               const std::function<Mesh(const voxel::VoxelSettings&, voxel::VoxelReport*)>& operation) {
  settle_exact_mesh(c);
  voxel::VoxelSettings s;
  s.voxel_size = times_radius(c, voxel_size_factor, op);
  s.adaptivity = c.voxel_adaptivity;
  s.triangulate = c.voxel_triangles;
  s.operation = "-" + op;
  s.check = exact::zero_area_or_crossing_defect;
  voxel::VoxelReport r;
  c.mesh = operation(s, &r);
  log_line(c, op, "voxel " + std::to_string(s.voxel_size) + ": " + r.summary());
}

void run_voxel_boolean(Context& c, const Arguments& a, BooleanOp kind, const std::string& op) {
  run_voxel(c, op, c.voxel_size, [&](const voxel::VoxelSettings& s, voxel::VoxelReport* r) {
    return voxel::voxel_boolean(c.mesh, *a[0].mesh, kind, s, r);
  });
}

void run_exact_boolean(Context& c, const Arguments& a, BooleanOp kind, const std::string& op) {
  const bool from_doubles = !c.exact_mesh;
  exact::ExactMesh& mesh = exact_working_mesh(c);
  exact::ExactMesh other(*a[0].mesh);
  exact::SolidOperand first{&mesh, "the working mesh", from_doubles ? &c.mesh : nullptr};
  exact::SolidOperand second{&other, a[0].text, a[0].mesh.get()};
  exact::BooleanReport r;
  exact::checked_boolean(first, second, kind, &r);
  if (first.reoriented) log_line(c, op, "the working mesh was inside-out; reoriented to bound its volume");
  if (second.reoriented) log_line(c, op, a[0].text + " was inside-out; reoriented to bound its volume");
  if (r.non_manifold_result)
    log_line(c, op, "the result is non-manifold (the solids touch along edges or at vertices): " +
                        std::to_string(r.split_elements) + " vertex copies keep the mesh valid");
}

// Runs the exact boolean. Returns "" when it succeeded, else why the exact path cannot take these
// operands: a failed precondition, or an exception CGAL raised on what our checks let through
// (faces touching along coincident edges). `intact` is false when CGAL may have left an exact
// working mesh half cut (a working mesh of doubles is always intact: its copy is discarded).
std::string exact_boolean_refusal(Context& c, const Arguments& a, BooleanOp kind, const std::string& op, bool& intact) {
  intact = true;
  try {
    run_exact_boolean(c, a, kind, op);
    return "";
  } catch (const PreconditionError& e) {
    return e.what();
  } catch (const Error&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    intact = false;
    return "-" + op + ": the exact path failed: " + one_line(e.what());
  }
}

void run_boolean(Context& c, const Arguments& a, BooleanOp kind, const std::string& op) {
  if (c.boolean_method == Context::BooleanMethod::Voxel) return run_voxel_boolean(c, a, kind, op);
  const bool from_doubles = !c.exact_mesh;
  bool intact = true;
  const std::string why = exact_boolean_refusal(c, a, kind, op, intact);
  if (why.empty()) return;
  if (!from_doubles && !intact) throw PreconditionError(why + " (on an exact result, which it may have left half cut)");
  if (c.boolean_method == Context::BooleanMethod::Exact)
    throw PreconditionError(why + "; or take the voxel path with -boolean voxel (or auto)");
  // The exact attempt may have fanned or reoriented a copy of doubles we still have.
  if (from_doubles) c.exact_mesh.reset();
  if (c.log) *c.log << "meshpro: warning: " << why << "; using the voxel path (-boolean auto)\n";
  run_voxel_boolean(c, a, kind, op);
}

std::vector<Operation> make_registry() {
  const ParamType R = ParamType::Real, I = ParamType::Int, F = ParamType::File;
  using Bound = Param::Bound;
  const Bound NonNegative = Bound::NonNegative, Positive = Bound::Positive, UnitInterval = Bound::UnitInterval;
  std::vector<Operation> ops;
  ops.push_back({"translate", {{"dx", R}, {"dy", R}, {"dz", R}}, "move every vertex by (dx, dy, dz)",
                 [](Context& c, const Arguments& a) { translate(c.mesh, vec(a, 0)); }});
  ops.push_back({"scale", {{"sx", R}, {"sy", R}, {"sz", R}}, "scale about the origin by (sx, sy, sz)",
                 [](Context& c, const Arguments& a) { scale(c.mesh, vec(a, 0)); }});
  ops.push_back({"rotate",
                 {{"angle", R}, {"px", R}, {"py", R}, {"pz", R}, {"vx", R}, {"vy", R}, {"vz", R}},
                 "rotate by angle radians, counter-clockwise about the line through p with direction v",
                 [](Context& c, const Arguments& a) { rotate(c.mesh, a[0].number, vec(a, 1), vec(a, 4)); }});
  ops.push_back({"noise", {{"factor", R, {}, NonNegative}},
                 "move each vertex randomly, at most factor x its average edge length (direction uniform; see -seed)",
                 [](Context& c, const Arguments& a) { add_noise(c.mesh, a[0].number, c.rng); }});
  ops.push_back({"inflate", {{"factor", R}},
                 "move each vertex along its normal by factor x its average edge length (negative deflates)",
                 [](Context& c, const Arguments& a) { inflate(c.mesh, a[0].number); }});
  ops.push_back({"fun", {},
                 "twist: turn each vertex about the vertical axis through the centre, from 0 at the bottom to a quarter "
                 "turn at the top",
                 [](Context& c, const Arguments&) { twist(c.mesh); }});
  ops.push_back({"smooth", {},
                 "Gaussian-weighted average of each vertex and its neighbours, sigma = its average edge length",
                 [](Context& c, const Arguments&) { smooth(c.mesh); }});
  ops.push_back({"sharpen", {}, "move each vertex by exactly the opposite of the -smooth displacement",
                 [](Context& c, const Arguments&) { sharpen(c.mesh); }});
  ops.push_back({"smoothbilateral", {},
                 "feature-preserving bilateral smoothing (Jones, Durand, Desbrun 2003): vertices move onto nearby face planes",
                 [](Context& c, const Arguments&) { smooth_bilateral(c.mesh); }});
  ops.push_back({"splitfaces", {}, "every k-gon becomes k+1 faces through its edge midpoints",
                 [](Context& c, const Arguments&) { split_faces(c.mesh); }});
  ops.push_back({"starfaces", {{"factor", R}},
                 "every face becomes a fan around its centroid, moved along the face normal by factor x the face's "
                 "average edge length",
                 [](Context& c, const Arguments& a) { star_faces(c.mesh, a[0].number); }});
  ops.push_back({"splitlongedges", {{"len", R, {}, Positive}}, "split edges longer than len x radius, longest first, until none is longer",
                 [](Context& c, const Arguments& a) {
                   const size_t splits = split_long_edges(c.mesh, times_radius(c, a[0].number, "splitlongedges"));
                   if (c.verbose && c.log) *c.log << "meshpro: -splitlongedges: " << splits << " edges split\n";
                 }});
  ops.push_back({"collapseshortedges", {{"len", R, {}, NonNegative}},
                 "collapse edges shorter than len x radius to their midpoints, shortest first (collapses that would "
                 "break manifoldness or flip a face are skipped and counted under -v)",
                 [](Context& c, const Arguments& a) {
                   const CollapseReport r = collapse_short_edges(c.mesh, times_radius(c, a[0].number, "collapseshortedges"));
                   if (c.verbose && c.log)
                     *c.log << "meshpro: -collapseshortedges: " << r.collapsed << " edges collapsed, " << r.skipped_nonmanifold
                            << " skipped (would break manifoldness), " << r.skipped_flip << " skipped (would flip a face)\n";
                 }});
  ops.push_back({"vertexcluster", {{"cell", R, {}, Positive}},
                 "merge the vertices of each grid cell of size cell x radius into their centroid, removing collapsed "
                 "and duplicate faces",
                 [](Context& c, const Arguments& a) {
                   const double h = times_radius(c, a[0].number, "vertexcluster");
                   BuildReport report;
                   cluster_vertices(c.mesh, {h, h, h}, &report);
                   log_repairs(c, "vertexcluster", report);
                 }});
  ops.push_back({"clustervertices", {{"dx", R, {}, Positive}, {"dy", R, {}, Positive}, {"dz", R, {}, Positive}},
                 "vertex clustering on a grid with spacings dx, dy, dz (absolute units)",
                 [](Context& c, const Arguments& a) {
                   BuildReport report;
                   cluster_vertices(c.mesh, vec(a, 0), &report);
                   log_repairs(c, "clustervertices", report);
                 }});
  ops.push_back({"truncate", {{"t", R}},
                 "cut off every vertex corner t (0-0.5) of the way along its edges, capping with planar faces",
                 [](Context& c, const Arguments& a) { truncate(c.mesh, a[0].number); }});
  ops.push_back({"bevel", {{"t", R}}, "truncate by t (0-0.5), then replace every original edge by a new face",
                 [](Context& c, const Arguments& a) { bevel(c.mesh, a[0].number); }});
  ops.push_back({"simplify", {{"f", R, {}, UnitInterval}},
                 "quadric-error (Garland-Heckbert) decimation to the fraction f (0-1) of the faces, keeping the mesh "
                 "manifold and its boundaries",
                 [](Context& c, const Arguments& a) {
                   const SimplifyReport r = simplify(c.mesh, a[0].number);
                   if (c.verbose && c.log)
                     *c.log << "meshpro: -simplify: " << r.collapsed << " edges collapsed, " << r.skipped << " collapses refused\n";
                 }});
  ops.push_back({"loop", {}, "Loop subdivision (triangle meshes; boundary rules for open meshes)",
                 [](Context& c, const Arguments&) { loop_subdivision(c.mesh); }});
  ops.push_back({"catmullclark", {}, "Catmull-Clark subdivision of any polygon mesh (boundary rules for open meshes)",
                 [](Context& c, const Arguments&) { catmull_clark_subdivision(c.mesh); }});
  ops.push_back({"bezier", {{"file", F}, {"m", I}, {"n", I}},
                 "add the Bezier surface of the m x n control grid in file (degree m-1 by n-1: cubic for 4 x 4; 4m x 4n vertices, triangulated)",
                 [](Context& c, const Arguments& a) {
                   append_mesh(c.mesh, bezier_surface(a[0].soup->points, grid_size(a[1], "-bezier", "m"), grid_size(a[2], "-bezier", "n")));
                 }});
  ops.push_back({"bspline", {{"file", F}, {"m", I}, {"n", I}},
                 "add the uniform cubic B-spline surface of the m x n control grid in file (4m x 4n vertices)",
                 [](Context& c, const Arguments& a) {
                   append_mesh(c.mesh, bspline_surface(a[0].soup->points, grid_size(a[1], "-bspline", "m"), grid_size(a[2], "-bspline", "n")));
                 }});
  ops.push_back({"revolution",
                 {{"file", F}, {"px", R}, {"py", R}, {"pz", R}, {"vx", R}, {"vy", R}, {"vz", R}, {"angle_step", R}},
                 "add the surface swept by the profile vertices of file around the axis (p, v) in steps of angle_step radians",
                 [](Context& c, const Arguments& a) {
                   append_mesh(c.mesh, revolution_surface(point_list(a[0]), vec(a, 1), vec(a, 4), a[7].number));
                 }});
  ops.push_back({"sweep", {{"file1", F}, {"file2", F}},
                 "add the surface swept by the cross-section polygon of file1 along the centerline of file2 "
                 "(rotation-minimizing frames; open ends capped)",
                 [](Context& c, const Arguments& a) { append_mesh(c.mesh, sweep_surface(point_list(a[0]), point_list(a[1]))); }});
  ops.push_back({"analyze", {},
                 "compute vertex normals (area-weighted) and Gaussian curvature (angle defect / mixed area) "
                 "and keep them on the mesh: OFF, OBJ and PLY outputs carry the normals, PLY the curvature",
                 [](Context& c, const Arguments&) { store_vertex_attributes(c.mesh); }, false});
  ops.push_back({"info", {},
                 "print counts, faces by degree, boundary loops, closedness, genus, exact self-intersections, "
                 "area, volume, bounding box, edge-length and curvature ranges",
                 [](Context& c, const Arguments&) {
                   print_info(c.mesh, *c.report, c.mesh_is_input ? &c.input_repairs : nullptr);
                 },
                 false});
  ops.push_back({"infojson", {},
                 "print -info's facts as one JSON object on one line on standard error (vertices, faces, "
                 "boundary edges, closed, manifold in the file, exact self-intersections, volume, ...), for scripts",
                 [](Context& c, const Arguments&) {
                   // meshpro's log is standard error; the viewer without -v shows it with the reports.
                   std::ostream* out = c.log ? c.log : c.report;
                   if (out) print_info_json(c.mesh, *out, c.mesh_is_input ? &c.input_repairs : nullptr);
                 },
                 false});
  ops.push_back({"seed", {{"n", I, {}, NonNegative}}, "seed the random generator for the operations that follow (default 426)",
                 [](Context& c, const Arguments& a) { c.rng.seed(static_cast<uint64_t>(a[0].integer)); }, false,
                 Operation::Uses::Nothing});
  ops.push_back({"fixholes", {},
                 "cover every hole with well-shaped triangles: each boundary loop triangulated, refined to its "
                 "surroundings' density and faired (Liepa); the result is closed",
                 [](Context& c, const Arguments&) {
                   const exact::HoleFillingReport r = exact::fill_holes(c.mesh);
                   log_line(c, "fixholes", std::to_string(r.holes) + " holes filled with " + std::to_string(r.faces_added) +
                                               " triangles and " + std::to_string(r.vertices_added) + " new vertices" +
                                               (r.not_faired ? ", " + std::to_string(r.not_faired) + " patches not faired" : ""));
                 }});
  ops.push_back({"fixcracks", {{"eps", R, {}, Positive}},
                 "merge boundary vertices within eps x radius of one another and insert those within it of a boundary "
                 "edge into it, stitching seams and cracks",
                 [](Context& c, const Arguments& a) {
                   const CrackReport r = fix_cracks(c.mesh, times_radius(c, a[0].number, "fixcracks"));
                   log_line(c, "fixcracks", std::to_string(r.merged_vertices) + " boundary vertices merged, " +
                                                std::to_string(r.t_junctions) + " T-junctions stitched; boundary loops " +
                                                std::to_string(r.boundary_loops_before) + " -> " +
                                                std::to_string(r.boundary_loops_after));
                   log_repairs(c, "fixcracks", r.rebuild);
                 }});
  const Operation::Uses exact = Operation::Uses::Exact;
  ops.push_back({"fixintersections", {},
                 "cut faces along their mutual intersections (exactly) and discard the smaller parts pinched off inside; "
                 "where three faces cross at one point (beyond CGAL 5.5's cutting), remove and refill the crossing regions",
                 [](Context& c, const Arguments&) {
                   // Faces that meet only at distinct vertices on one point (a seam) do not cross; CGAL's
                   // own test calls them crossing. A mesh of doubles with no crossings passes untouched.
                   if (!c.exact_mesh && exact::count_self_intersections(c.mesh) == 0) {
                     log_line(c, "fixintersections", "no face crosses another; the mesh is unchanged");
                     return;
                   }
                   exact::ExactMesh& mesh = exact_working_mesh(c);
                   const exact::SelfIntersectionReport r = exact::fix_self_intersections(mesh);
                   if (r.refilled)
                     log_line(c, "fixintersections", r.why_refilled + "; removed and refilled the crossing regions instead (" +
                                                         std::to_string(r.refilled_faces) + " fewer faces; the shape changes there)");
                 },
                 true, exact});
  const std::string method_note = " (exact corefinement, or level sets after -boolean voxel)";
  ops.push_back({"intersect", {{"file", F}}, "boolean intersection with the solid in file" + method_note,
                 [](Context& c, const Arguments& a) { run_boolean(c, a, BooleanOp::Intersection, "intersect"); }, true, exact});
  ops.push_back({"subtract", {{"file", F}}, "boolean difference: the working solid minus the solid in file" + method_note,
                 [](Context& c, const Arguments& a) { run_boolean(c, a, BooleanOp::Difference, "subtract"); }, true, exact});
  ops.push_back({"union", {{"file", F}}, "boolean union with the solid in file" + method_note,
                 [](Context& c, const Arguments& a) { run_boolean(c, a, BooleanOp::Union, "union"); }, true, exact});
  ops.push_back({"crop", {{"a", R}, {"b", R}, {"c", R}, {"d", R}},
                 "keep the part on the positive side of the plane ax + by + cz + d = 0, clipping exactly (a face in "
                 "the plane is kept when it faces the negative side)",
                 [](Context& c, const Arguments& a) { run_crop(c, a, false); }, true, exact});
  ops.push_back({"cropcap", {{"a", R}, {"b", R}, {"c", R}, {"d", R}},
                 "-crop, then close a closed input with the planar cap: the result is a closed solid",
                 [](Context& c, const Arguments& a) { run_crop(c, a, true); }, true, exact});
  const Operation::Uses nothing = Operation::Uses::Nothing;
  ops.push_back({"boolean", {{"method", ParamType::Choice, {"exact", "voxel", "auto"}}},
                 "method of the booleans that follow: exact (default; needs closed solids free of self-intersections), "
                 "voxel (level sets: takes holes, cracks, self-intersections; rounds sharp edges), or auto (exact "
                 "when both operands allow it, else voxel with a warning)",
                 [](Context& c, const Arguments& a) {
                   c.boolean_method = a[0].text == "exact"   ? Context::BooleanMethod::Exact
                                      : a[0].text == "voxel" ? Context::BooleanMethod::Voxel
                                                             : Context::BooleanMethod::Auto;
                 },
                 false, nothing});
  ops.push_back({"voxelsize", {{"h", R, {}, Positive}},
                 "voxel edge of the voxel path, x radius of the working mesh when each voxel operation runs "
                 "(default 0.01)",
                 [](Context& c, const Arguments& a) {
                   c.voxel_size = a[0].number;
                 },
                 false, nothing});
  ops.push_back({"voxeladaptivity", {{"a", R, {}, UnitInterval}},
                 "adaptivity of the voxel path's surface extraction, 0 (default: uniform quads) to 1 (fewer, larger "
                 "faces in flat regions)",
                 [](Context& c, const Arguments& a) {
                   c.voxel_adaptivity = a[0].number;
                 },
                 false, nothing});
  ops.push_back({"voxeltriangles", {}, "the voxel operations that follow output triangles instead of quads",
                 [](Context& c, const Arguments&) { c.voxel_triangles = true; }, false, nothing});
  ops.push_back({"voxelremesh", {{"h", R, {}, Positive}},
                 "rebuild the mesh as the isosurface of its own level set (voxel edge h x radius): a watertight, "
                 "manifold copy of a broken mesh",
                 [](Context& c, const Arguments& a) {
                   run_voxel(c, "voxelremesh", a[0].number, [&](const voxel::VoxelSettings& s, voxel::VoxelReport* r) {
                     return voxel::voxel_remesh(c.mesh, s, r);
                   });
                 }});
  ops.push_back({"offset", {{"d", R}},
                 "grow (d > 0) or shrink (d < 0) the solid by d x radius through its level set (voxel edge as "
                 "-voxelsize); sharp edges grow round",
                 [](Context& c, const Arguments& a) {
                   run_voxel(c, "offset", c.voxel_size, [&](const voxel::VoxelSettings& s, voxel::VoxelReport* r) {
                     return voxel::offset_solid(c.mesh, times_radius(c, a[0].number, "offset"), s, r);
                   });
                 }});
  return ops;
}
}  // namespace

void settle_exact_mesh(Context& c) {
  if (!c.exact_mesh) return;
  exact::RoundingReport report;
  const auto start = std::chrono::steady_clock::now();
  c.mesh = exact::round_to_mesh(*c.exact_mesh, c.exact_producer, &report);
  c.exact_mesh.reset();
  // Checking what rounding broke can take long on results with many constructed points: say so.
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.3f s", seconds_since(start));
  const std::string summary = report.summary();
  log_line(c, c.exact_producer, "rounding to double, checked exactly: " + std::string(seconds) + (summary.empty() ? "" : ", " + summary));
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

exact::ExactMesh& exact_working_mesh(Context& c) {
  if (!c.exact_mesh) c.exact_mesh = std::make_shared<exact::ExactMesh>(c.mesh);
  return *c.exact_mesh;
}

const std::vector<Operation>& operations() {
  static const std::vector<Operation> registry = make_registry();
  return registry;
}

const Operation* find_operation(std::string_view name) {
  for (const Operation& op : operations())
    if (op.name == name) return &op;
  return nullptr;
}

std::string parameter_list(const Operation& op) {
  std::string s;
  for (const Param& p : op.params) {
    if (!s.empty()) s += ' ';
    if (p.type != ParamType::Choice) {
      s += p.name;
      continue;
    }
    for (size_t k = 0; k < p.choices.size(); ++k) s += (k ? "|" : "") + p.choices[k];
  }
  return s;
}

std::string markdown_table() {
  std::string s = "| operation | parameters | what it does |\n|---|---|---|\n";
  auto escape_bars = [](std::string text) {
    for (size_t at = text.find('|'); at != std::string::npos; at = text.find('|', at + 2)) text.replace(at, 1, "\\|");
    return text;
  };
  for (const Operation& op : operations())
    s += "| `-" + op.name + "` | " + escape_bars(parameter_list(op)) + " | " + op.help + " |\n";
  return s;
}

std::string help_text() {
  std::ostringstream out;
  out << "usage: meshpro IN OUT [-op [param ...]] ...\n"
         "  IN: .off .ray .obj .ply .stl, or an image (.png .jpg .ppm) read as a height field\n"
         "  OUT: .off .ray .obj .ply (binary) .stl (binary), or - for OFF on standard output\n"
         "  'x radius' parameters are multiplied by half the bounding-box diagonal of the working mesh\n\n"
         "operations, applied in the order given:\n";
  size_t width = 0;
  for (const Operation& op : operations()) width = std::max(width, op.name.size() + 2 + parameter_list(op).size());
  for (const Operation& op : operations()) {
    std::string head = "-" + op.name;
    const std::string params = parameter_list(op);
    if (!params.empty()) head += " " + params;
    out << "  " << head << std::string(width + 2 - head.size(), ' ') << op.help << "\n";
  }
  out << "\nflags:\n"
         "  -help" << std::string(width - 3, ' ') << "print this list (-help markdown: as the README's table)\n"
         "  -v" << std::string(width, ' ') << "print per-operation timing and mesh counts on standard error\n"
         "\nexit codes: 0 success, 1 usage, 2 unreadable or malformed input, 3 an operation's precondition "
         "failed, 4 output could not be written\n";
  return out.str();
}

}  // namespace meshpro::cli
