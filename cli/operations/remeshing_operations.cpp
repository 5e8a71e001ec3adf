// The registry's entries for remeshing: faces split, edges split and collapsed, vertices clustered, corners truncated,
// decimation (approx/remeshing/).
#include "approx/remeshing/edge_split_collapse.h"
#include "approx/remeshing/face_split_star.h"
#include "approx/remeshing/quadric_simplification.h"
#include "approx/remeshing/truncate_bevel.h"
#include "approx/remeshing/vertex_cluster.h"
#include "cli/operations/families.h"
#include "cli/operations/operation_support.h"

namespace meshpro::cli {

std::vector<Operation> remeshing_operations() {
  return {
      {"splitfaces",
       {},
       "every k-gon becomes k+1 faces through its edge midpoints",
       [](Context& c, const Arguments&) {
         logging_repairs(c, "splitfaces", [&](BuildReport* repairs) { split_faces(c.mesh, repairs); });
       }},
      {"starfaces",
       {real("factor")},
       "every face becomes a fan around its centroid, moved along the face normal by factor x the face's "
       "average edge length",
       [](Context& c, const Arguments& a) {
         logging_repairs(c, "starfaces", [&](BuildReport* repairs) { star_faces(c.mesh, a[0].number, repairs); });
       }},
      {"splitlongedges",
       {real("len", Bound::Positive)},
       "split edges longer than len x radius, longest first, until none is longer",
       [](Context& c, const Arguments& a) {
         const size_t splits = split_long_edges(c.mesh, times_radius(c, a[0].number, "splitlongedges"));
         log_line(c, "splitlongedges", std::to_string(splits) + " edges split");
       }},
      {"collapseshortedges",
       {real("len", Bound::NonNegative)},
       "collapse edges shorter than len x radius to their midpoints, shortest first (collapses that would "
       "break manifoldness or flip a face are skipped and counted under -v)",
       [](Context& c, const Arguments& a) {
         const CollapseReport r = collapse_short_edges(c.mesh, times_radius(c, a[0].number, "collapseshortedges"));
         log_line(c, "collapseshortedges",
                  std::to_string(r.collapsed) + " edges collapsed, " + std::to_string(r.skipped_nonmanifold) +
                      " skipped (would break manifoldness), " + std::to_string(r.skipped_flip) +
                      " skipped (would flip a face)");
       }},
      {"vertexcluster",
       {real("cell", Bound::Positive)},
       "merge the vertices of each grid cell of size cell x radius into their centroid, removing collapsed "
       "and duplicate faces",
       [](Context& c, const Arguments& a) {
         const double h = times_radius(c, a[0].number, "vertexcluster");
         logging_repairs(c, "vertexcluster", [&](BuildReport* repairs) {
           cluster_vertices(c.mesh, {h, h, h}, repairs);
         });
       }},
      {"clustervertices",
       {real("dx", Bound::Positive), real("dy", Bound::Positive), real("dz", Bound::Positive)},
       "vertex clustering on a grid with spacings dx, dy, dz (absolute units)",
       [](Context& c, const Arguments& a) {
         logging_repairs(c, "clustervertices",
                         [&](BuildReport* repairs) { cluster_vertices(c.mesh, vec(a, 0), repairs); });
       }},
      {"truncate",
       {real("t", Bound::AtMostHalf)},
       "cut off every vertex corner t (0-0.5) of the way along its edges, capping with planar faces",
       [](Context& c, const Arguments& a) {
         logging_repairs(c, "truncate", [&](BuildReport* repairs) { truncate(c.mesh, a[0].number, repairs); });
       }},
      {"bevel",
       {real("t", Bound::PositiveAtMostHalf)},
       "truncate by t (0-0.5), then replace every original edge by a new face",
       [](Context& c, const Arguments& a) {
         logging_repairs(c, "bevel", [&](BuildReport* repairs) { bevel(c.mesh, a[0].number, repairs); });
       }},
      {"simplify",
       {real("f", Bound::UnitInterval)},
       "quadric-error (Garland-Heckbert) decimation to the fraction f (0-1) of the faces, keeping the mesh "
       "manifold and its boundaries",
       [](Context& c, const Arguments& a) {
         const SimplifyReport r = simplify(c.mesh, a[0].number);
         log_line(
             c, "simplify",
             std::to_string(r.collapsed) + " edges collapsed, " + std::to_string(r.skipped) + " collapses refused");
       }},
  };
}

}  // namespace meshpro::cli
