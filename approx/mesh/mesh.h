#pragma once
// The shared double-precision polygon mesh of meshpro: an index-based halfedge structure
// (n-gon faces, explicit boundary halfedges, halfedges allocated in opposite pairs h, h^1).
//
// Why hand-written rather than CGAL's Surface_mesh: building from a soup here is a linear
// counting-sort pass that also repairs the soup (see BuildReport), and flat arrays keep the
// double-precision operations cache-friendly; benchmarks/ measures it against Surface_mesh.
//
// Invariants after construction: every edge has at most two faces, every vertex has a single
// fan of faces, orientation is consistent across every interior edge, and the outgoing halfedge
// of a boundary vertex is a boundary halfedge. Isolated vertices are kept (they have no halfedge).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "approx/mesh/polygon_soup.h"
#include "approx/mesh/vec3.h"

namespace meshpro {

class MeshFromSoup;

using Index = uint32_t;
inline constexpr Index kInvalid = 0xFFFFFFFFu;

// What building a mesh from a soup had to repair; reported under -v, never applied silently.
struct BuildReport {
  size_t merged_duplicate_vertices = 0;   // exact-duplicate points merged into one vertex
  size_t dropped_degenerate_faces = 0;    // faces with fewer than 3 distinct vertices
  size_t split_pinched_faces = 0;         // faces that visit one vertex twice, split at it
  size_t dropped_duplicate_faces = 0;     // faces on exactly the vertex set of an earlier face
  size_t flipped_faces = 0;               // faces reversed to agree with their neighbours
  size_t cut_nonorientable_edges = 0;     // edges cut because no consistent orientation exists
  size_t split_nonmanifold_edges = 0;     // edges with more than two faces, split apart
  size_t split_nonmanifold_vertices = 0;  // extra vertex copies made for vertices with several fans
  // Not a repair: vertices at the same point as an earlier one, kept apart because the faces are
  // a closed oriented manifold with them apart (a solid touching itself, written with a copy of
  // each point for each fan), which merging them would pinch and the edge splits then open.
  size_t kept_coincident_vertices = 0;

  bool any_repair() const;
  // One line, e.g. "merged 3 duplicate vertices, flipped 2 faces"; "" when nothing was repaired.
  std::string summary() const;
};

class Mesh {
 public:
  Mesh() = default;

  // Builds a valid mesh from a soup, repairing what it can (see BuildReport).
  // Throws InputError for an index out of range or a non-finite coordinate.
  // `points_distinct`: the caller knows no two points are equal (an isosurface extractor's output),
  // so the duplicate merge, a hash of every point, is skipped.
  static Mesh from_soup(const PolygonSoup& soup, BuildReport* report = nullptr, bool points_distinct = false);
  // The fast path for soups known to be clean (an isosurface extractor's output): when the soup is
  // a closed, consistently oriented 2-manifold (every directed edge once, its reverse once, one
  // fan per vertex, no face visiting a vertex twice, finite points), builds it in a few linear
  // passes with no repair and no point merge; otherwise returns nullopt and the caller uses
  // from_soup, which repairs. Faces keep their order and vertex order.
  static std::optional<Mesh> from_closed_manifold_soup(const PolygonSoup& soup);
  // The same on faces given as offsets into a corner list, with borders allowed unless `closed`:
  // consistently oriented faces, each edge in at most two, one fan of faces per vertex, no face
  // repeated. Empty offsets: every face a triangle, three corners each. The points are moved into
  // the mesh when it is built, and left as they are when not.
  static std::optional<Mesh> build_oriented_manifold(std::vector<Vec3>& points, const std::vector<uint32_t>& offsets,
                                                     const std::vector<uint32_t>& corners, bool closed);
  // The same, freeing the corners as soon as the mesh is sure to be built (before most of its
  // links are made), and leaving them as they are when not.
  static std::optional<Mesh> build_oriented_manifold(std::vector<Vec3>& points, const std::vector<uint32_t>& offsets,
                                                     std::vector<uint32_t>&& corners, bool closed);
  // The faces and points of the mesh, in mesh order.
  PolygonSoup to_soup() const;

  // Builds a mesh from complete halfedge connectivity, for algorithms that know it (subdivision):
  // halfedges in opposite pairs h, h^1; to_vertex, next and face (kInvalid on boundary halfedges)
  // for each. prev, the face halfedges and the vertex halfedges (boundary ones preferred) are
  // derived. The caller guarantees the invariants listed at the top of this file.
  static Mesh from_halfedges(std::vector<Vec3> positions, std::vector<Index> to_vertex, std::vector<Index> next,
                             std::vector<Index> face, size_t num_faces);

  size_t num_vertices() const { return positions_.size(); }
  size_t num_faces() const { return face_halfedge_.size(); }
  size_t num_halfedges() const { return to_vertex_.size(); }
  size_t num_edges() const { return to_vertex_.size() / 2; }
  bool empty() const { return positions_.empty(); }

  // Geometry. Every change to positions or topology bumps version(), which invalidates the
  // stored attributes computed for an earlier version.
  const Vec3& position(Index v) const { return positions_[v]; }
  const std::vector<Vec3>& positions() const { return positions_; }
  void set_position(Index v, const Vec3& p) {
    positions_[v] = p;
    ++version_;
  }
  std::vector<Vec3>& positions_for_update() {
    ++version_;
    return positions_;
  }
  uint64_t version() const { return version_; }

  // Connectivity.
  Index to_vertex(Index h) const { return to_vertex_[h]; }
  Index from_vertex(Index h) const { return to_vertex_[h ^ 1u]; }
  Index next(Index h) const { return next_[h]; }
  Index prev(Index h) const { return prev_[h]; }
  static Index opposite(Index h) { return h ^ 1u; }
  static Index edge(Index h) { return h >> 1; }
  static Index edge_halfedge(Index e) { return e << 1; }
  Index face(Index h) const { return face_[h]; }  // kInvalid for a boundary halfedge
  bool is_boundary_halfedge(Index h) const { return face_[h] == kInvalid; }
  bool is_boundary_edge(Index e) const { return face_[2 * e] == kInvalid || face_[2 * e + 1] == kInvalid; }
  Index face_halfedge(Index f) const { return face_halfedge_[f]; }
  // An outgoing halfedge; a boundary one for boundary vertices; kInvalid when isolated.
  Index vertex_halfedge(Index v) const { return vertex_halfedge_[v]; }
  bool is_isolated(Index v) const { return vertex_halfedge_[v] == kInvalid; }
  bool is_boundary_vertex(Index v) const {
    const Index h = vertex_halfedge_[v];
    return h != kInvalid && face_[h] == kInvalid;
  }
  bool is_closed() const;

  // Calls fn(h) for each halfedge of face f, in order; to_vertex(h) walks the face's corners.
  template <class Fn>
  void for_each_face_halfedge(Index f, Fn&& fn) const {
    const Index h0 = face_halfedge_[f];
    Index h = h0;
    do {
      fn(h);
      h = next_[h];
    } while (h != h0);
  }
  // Calls fn(h) for each outgoing halfedge of v (boundary ones included): O(valence).
  template <class Fn>
  void for_each_outgoing(Index v, Fn&& fn) const {
    const Index h0 = vertex_halfedge_[v];
    if (h0 == kInvalid) return;
    Index h = h0;
    do {
      fn(h);
      h = next_[h ^ 1u];
    } while (h != h0);
  }
  // Calls fn(a, b, c) with the vertices of each triangle of the fan of face f from its first
  // corner: the one triangulation every fan-based computation (volume, STL, tests) agrees on.
  template <class Fn>
  void for_each_fan_triangle(Index f, Fn&& fn) const {
    const Index h0 = face_halfedge_[f];
    const Index a = to_vertex_[h0];
    for (Index h = next_[h0]; next_[h] != h0; h = next_[h]) fn(a, to_vertex_[h], to_vertex_[next_[h]]);
  }
  size_t face_degree(Index f) const;
  size_t valence(Index v) const;

  // Connectivity editing: the Euler operations of pmp-library's SurfaceMesh and OpenMesh, which
  // the edge split, edge collapse and simplification algorithms use. What they remove is only
  // marked deleted: until garbage_collection() compacts the arrays (keeping the order of what
  // survives), counts include deleted elements and only the accessors, find_halfedge and these
  // operations may be used. Each bumps version().
  //
  // Inserts a vertex at p into the edge of h; both sides (faces or boundary) gain it as a corner,
  // and h then ends at it. Returns the new vertex.
  Index split_edge(Index h, const Vec3& p);
  // Splits the face of h0 and h1 (two halfedges of one face whose ends are not joined by one of
  // its edges) with a new edge from to_vertex(h0) to to_vertex(h1). The part holding h0 keeps the
  // face's index, the part holding h1 is a new face. Returns the new halfedge leaving to_vertex(h0).
  Index insert_edge(Index h0, Index h1);
  // Whether collapsing h (from_vertex(h) into to_vertex(h)) keeps the mesh a 2-manifold of the
  // same topology: the link condition (the two ends share no neighbour but the third corners of
  // the triangles on the edge), no interior edge between two boundary vertices (it would pinch),
  // and no two faces made equal or a face made to visit a vertex twice.
  bool is_collapse_ok(Index h) const;
  // Removes from_vertex(h), joining its edges to to_vertex(h): triangles on the edge disappear,
  // larger faces lose a corner. Needs is_collapse_ok(h).
  void collapse_edge(Index h);
  // The halfedge from a to b, or kInvalid: O(valence of a).
  Index find_halfedge(Index a, Index b) const;
  bool is_deleted_vertex(Index v) const { return !vertex_deleted_.empty() && vertex_deleted_[v]; }
  bool is_deleted_face(Index f) const { return !face_deleted_.empty() && face_deleted_[f]; }
  bool is_deleted_edge(Index e) const { return !edge_deleted_.empty() && edge_deleted_[e]; }
  bool has_garbage() const { return has_garbage_; }
  // Drops deleted elements and renumbers the rest in their order.
  void garbage_collection();

  // Closing holes in place: `points` become vertices num_vertices(), num_vertices() + 1, ...; each
  // of `triangles` (corners among old and new vertices) becomes a face, appended in order. The
  // triangles must fit the borders exactly: each edge of theirs is a border halfedge of the mesh in
  // the triangle's direction, or a new edge that two of them use in opposite directions; they take
  // whole border loops, double no existing triangle, and leave every vertex a single fan. Then the
  // mesh is changed and the returned record can undo it; otherwise nullopt, the mesh unchanged.
  struct BorderClosing {
    size_t vertices = 0, halfedges = 0, faces = 0;  // the counts before
    std::vector<std::array<Index, 3>> claimed;      // border halfedges taken: {h, next, prev} before
  };
  std::optional<BorderClosing> close_borders(const std::vector<Vec3>& points,
                                             const std::vector<std::array<Index, 3>>& triangles);
  // Removes what close_borders added, restoring the borders (no other edit in between).
  void reopen_borders(const BorderClosing& closing);

  // Attributes computed by analysis (or read from the file), valid while version() is unchanged.
  struct VertexAttributes {
    uint64_t version = ~uint64_t{0};
    std::vector<Vec3> normals;
    std::vector<double> curvature;  // Gaussian curvature, angle defect / mixed area
  };
  const VertexAttributes& attributes() const { return attributes_; }
  bool has_normals() const { return attributes_.version == version_ && !attributes_.normals.empty(); }
  bool has_curvature() const { return attributes_.version == version_ && !attributes_.curvature.empty(); }
  void set_vertex_normals(std::vector<Vec3> normals);
  void set_vertex_curvature(std::vector<double> curvature);

 private:
  friend class MeshFromSoup;  // the repairing build (mesh_from_soup.cpp)
  // The builds above; release_corners, when given, is freed once the mesh is sure to be built.
  static std::optional<Mesh> build_oriented_manifold(std::vector<Vec3>& points, const std::vector<uint32_t>& offsets,
                                                     const std::vector<uint32_t>& corners, bool closed,
                                                     std::vector<uint32_t>* release_corners);
  std::vector<Vec3> positions_;
  std::vector<Index> vertex_halfedge_;
  std::vector<Index> to_vertex_, next_, prev_, face_;
  std::vector<Index> face_halfedge_;
  uint64_t version_ = 0;
  VertexAttributes attributes_;
  // Deletion marks of the editing operations; empty until something is deleted.
  std::vector<char> vertex_deleted_, face_deleted_, edge_deleted_;
  bool has_garbage_ = false;

  Index new_edge(Index from, Index to);
  void mark_deleted(std::vector<char>& marks, size_t size, Index element);
  void prefer_boundary_halfedge(Index v);
  void remove_edge_keeping_faces(Index h);
  void remove_two_edge_loop(Index h);
};

}  // namespace meshpro
