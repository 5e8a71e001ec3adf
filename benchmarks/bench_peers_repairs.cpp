// meshpro's crop and cap, crack stitching and hole filling against CGAL's clip, stitch_borders and
// triangulate_refine_and_fair_hole called directly on the same sphere (bench_peers.h).
#include <CGAL/Polygon_mesh_processing/clip.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>

#include <algorithm>
#include <iterator>
#include <utility>
#include <vector>

#include "approx/analysis/normals_curvature.h"
#include "bench_peers.h"
#include "exact/crack_fixing.h"
#include "exact/crop.h"
#include "exact/exact_mesh.h"
#include "exact/hole_filling.h"
#include "exact/rounding.h"
#include "exact/self_intersections.h"
#include "peers.h"

namespace meshpro::bench {

namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

// The sphere without its faces above z = 0.8: one cap-shaped hole, the same for both fillers.
Mesh with_cap_hole(const Mesh& sphere) {
  PolygonSoup soup;
  soup.points = sphere.positions();
  for (Index f = 0; f < sphere.num_faces(); ++f) {
    if (face_centroid(sphere, f).z > 0.8) continue;
    sphere.for_each_face_halfedge(f, [&](Index h) { soup.face_vertices.push_back(sphere.to_vertex(h)); });
    soup.close_face();
  }
  return Mesh::from_soup(soup);
}

// The sphere without the rings of faces around its top vertex that leave a hole of at least 53
// rim edges: the small hole of a scan, the rest of the mesh untouched.
Mesh with_small_hole(const Mesh& sphere) {
  Index top = 0;
  for (Index v = 1; v < sphere.num_vertices(); ++v)
    if (sphere.position(v).z > sphere.position(top).z) top = v;
  std::vector<char> removed(sphere.num_faces(), 0), inside(sphere.num_vertices(), 0);
  std::vector<Index> ring = {top};
  for (size_t rim_edges = 0; rim_edges < 53 && !ring.empty();) {
    for (Index v : ring) {
      inside[v] = 1;
      sphere.for_each_outgoing(v, [&](Index h) {
        if (sphere.face(h) != kInvalid) removed[sphere.face(h)] = 1;
      });
    }
    // The next ring: the vertices of removed faces not yet inside; the rim: the edges between them.
    std::vector<Index> next;
    rim_edges = 0;
    for (Index f = 0; f < sphere.num_faces(); ++f) {
      if (!removed[f]) continue;
      sphere.for_each_face_halfedge(f, [&](Index h) {
        const Index v = sphere.to_vertex(h);
        if (!inside[v] && std::find(next.begin(), next.end(), v) == next.end()) next.push_back(v);
        const Index across = sphere.face(Mesh::opposite(h));
        rim_edges += across == kInvalid || !removed[across];
      });
    }
    ring = rim_edges < 53 ? next : std::vector<Index>{};
  }
  PolygonSoup soup;
  soup.points = sphere.positions();
  for (Index f = 0; f < sphere.num_faces(); ++f) {
    if (removed[f]) continue;
    sphere.for_each_face_halfedge(f, [&](Index h) { soup.face_vertices.push_back(sphere.to_vertex(h)); });
    soup.close_face();
  }
  return Mesh::from_soup(soup);
}

// meshpro's -fixholes against CGAL's hole filler on the first border loop, one row per hole.
void bench_fill(const Options& options, const std::string& operation, const std::string& input, const Mesh& holed) {
  const OneCpuForEveryTool one_cpu;  // both fillers, and meshpro's crossing check of the patch, run on one thread
  measure(options, operation, input, holed.num_faces(), "meshpro", [&] {
    Mesh m = holed;  // the working mesh, filled in place
    const double t0 = now();
    exact::fill_holes(m);
    Sample sample{seconds_since(t0), m.num_faces()};
    sample.double_mesh_bytes = double_mesh_bytes(holed) + double_mesh_bytes(m);
    return sample;
  });
  measure(options, operation, input, holed.num_faces(), "CGAL triangulate_refine_and_fair_hole", [&] {
    CgalMesh m = to_cgal(holed);
    CgalMesh::Halfedge_index border;
    for (auto h : m.halfedges())
      if (m.is_border(h)) {
        border = h;
        break;
      }
    const double t0 = now();
    std::vector<CgalMesh::Face_index> patch;
    std::vector<CgalMesh::Vertex_index> added;
    PMP::triangulate_refine_and_fair_hole(m, border, std::back_inserter(patch), std::back_inserter(added));
    return Sample{seconds_since(t0), m.number_of_faces()};
  });
}

}  // namespace

void bench_repairs(const Options& options, const std::string& input, const Mesh& sphere) {
  const size_t faces = sphere.num_faces();
  // The same half: CGAL keeps the negative side of its plane, meshpro the positive side of its.
  // From doubles to doubles, as the pipeline runs it: the exact mesh made from the working mesh,
  // cropped (and capped), and rounded with its check. CGAL's clip of a closed mesh closes it with clip_volume.
  for (const bool cap : {false, true}) {
    const std::string operation = cap ? "crop and cap" : "crop";
    measure(options, operation, input, faces, "meshpro", [&] {
      Mesh working = sphere;  // the pipeline's working mesh, which moves into the exact one
      const double t0 = now();
      exact::ExactMesh m(std::move(working));
      exact::crop(m, 0, -0.3, -1, 0.1, cap);
      double rounding = 0;
      const Mesh out = rounded_and_timed(std::move(m), cap ? "cropcap" : "crop", rounding);
      Sample sample{seconds_since(t0), out.num_faces()};
      sample.rounding_seconds = rounding;
      sample.double_mesh_bytes = double_mesh_bytes(sphere) + double_mesh_bytes(out);
      return sample;
    });
    measure(options, operation, input, faces, cap ? "CGAL clip_volume" : "CGAL clip", [&] {
      CgalMesh m = to_cgal(sphere);
      const double t0 = now();
      PMP::clip(m, CgalKernel::Plane_3(0, 0.3, 1, -0.1), CGAL::parameters::clip_volume(cap));
      return Sample{seconds_since(t0), m.number_of_faces()};
    });
  }
  // -info's exact count of crossing face pairs against CGAL's test, both on two threads (the
  // sphere has none, so both search every pair of overlapping boxes).
  measure(options, "count crossing face pairs", input, faces, "meshpro", [&] {
    const double t0 = now();
    const size_t crossings = exact::count_self_intersections(sphere);
    return Sample{seconds_since(t0), crossings};
  });
  measure(options, "count crossing face pairs", input, faces, "CGAL does_self_intersect", [&] {
    const CgalMesh m = to_cgal(sphere);
    const double t0 = now();
    const bool crossing = PMP::does_self_intersect<CGAL::Parallel_if_available_tag>(m);
    return Sample{seconds_since(t0), crossing ? 1u : 0u};
  });
  // The sphere cut along z = 0 into two halves with their own copies of the seam vertices.
  // The same seam: the lower half's own copies of the seam vertices, then -fixcracks.
  measure(options, "stitch a seam", input, faces, "meshpro", [&] {
    PolygonSoup soup;
    soup.points = sphere.positions();
    std::vector<uint32_t> copy(soup.points.size(), UINT32_MAX);
    for (Index f = 0; f < sphere.num_faces(); ++f) {
      const bool lower = face_centroid(sphere, f).z < 0;
      sphere.for_each_face_halfedge(f, [&](Index h) {
        const Index v = sphere.to_vertex(h);
        if (!lower) return soup.face_vertices.push_back(v);
        // Moved by 1e-9 so that reading does not weld the copies back.
        if (copy[v] == UINT32_MAX)
          copy[v] = static_cast<uint32_t>(soup.points.size()), soup.points.push_back(soup.points[v] + Vec3{1e-9, 0, 0});
        soup.face_vertices.push_back(copy[v]);
      });
      soup.close_face();
    }
    Mesh m = Mesh::from_soup(soup);
    const double t0 = now();
    exact::fix_cracks(m, 1e-6);
    return Sample{seconds_since(t0), m.num_faces()};
  });
  measure(options, "stitch a seam", input, faces, "CGAL stitch_borders", [&] {
    std::vector<CgalKernel::Point_3> points;
    for (const Vec3& p : sphere.positions()) points.emplace_back(p.x, p.y, p.z);
    std::vector<size_t> copy(points.size(), size_t(-1));
    std::vector<std::vector<size_t>> polygons;
    for (Index f = 0; f < sphere.num_faces(); ++f) {
      std::vector<size_t> poly;
      const bool lower = face_centroid(sphere, f).z < 0;
      sphere.for_each_face_halfedge(f, [&](Index h) {
        const Index v = sphere.to_vertex(h);
        if (!lower) return poly.push_back(v);
        if (copy[v] == size_t(-1)) copy[v] = points.size(), points.push_back(points[v]);
        poly.push_back(copy[v]);
      });
      polygons.push_back(poly);
    }
    CgalMesh m;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, m);
    const double t0 = now();
    PMP::stitch_borders(m);
    return Sample{seconds_since(t0), m.number_of_faces()};
  });
  bench_fill(options, "fill a hole", input, with_cap_hole(sphere));
  bench_fill(options, "fill a 53-edge hole", input, with_small_hole(sphere));
}

}  // namespace meshpro::bench
