// Mesh::from_soup, the repairing build (MeshFromSoup, one named step per repair). The fast build
// of soups that need no repair is in manifold_build.cpp.
#include <algorithm>
#include <exception>
#include <optional>
#include <string>
#include <thread>

#include "approx/common/errors.h"
#include "approx/mesh/mesh.h"

namespace meshpro {

namespace {
// Soups of at least this many points weld on one thread while the other builds the mesh.
constexpr size_t kOverlappedWeldPoints = size_t{1} << 16;

// Open-addressing hash of exact point coordinates, for merging exact duplicates in O(n).
class PointWelder {
 public:
  explicit PointWelder(size_t n) {
    size_t cap = 16;
    while (cap < 2 * n) cap <<= 1;
    slots_.assign(cap, kEmpty);
    mask_ = cap - 1;
  }
  // Returns the index of the first point equal to p, inserting `index` if there is none.
  Index find_or_insert(const std::vector<Vec3>& points, const Vec3& p, Index index) {
    const size_t h = hash(p);
    // Each slot holds a point's index and the high bits of its hash: only a point whose bits
    // agree is read for the comparison, so probing past other points costs no lookup of theirs.
    const uint64_t tag = uint64_t(h >> 32) << 32;
    size_t i = h & mask_;
    while (true) {
      const uint64_t slot = slots_[i];
      if (slot == kEmpty) {
        slots_[i] = tag | index;
        return index;
      }
      const Index s = static_cast<Index>(slot);
      if ((slot & ~uint64_t{0xFFFFFFFFu}) == tag && points[s] == p) return s;
      i = (i + 1) & mask_;
    }
  }

 private:
  static size_t hash(const Vec3& p) { return Vec3Hash{}(p); }
  static constexpr uint64_t kEmpty = ~uint64_t{0};
  std::vector<uint64_t> slots_;
  size_t mask_ = 0;
};

// Faces after welding and cleaning, as a flat list.
struct CleanFaces {
  std::vector<Index> offsets{0};
  std::vector<Index> verts;
  size_t size() const { return offsets.size() - 1; }
  Index degree(size_t f) const { return offsets[f + 1] - offsets[f]; }
};

// Removes consecutive repeats and splits a polygon that visits a vertex twice into simple loops.
void clean_polygon(const Index* begin, size_t n, CleanFaces& out, BuildReport& report, std::vector<Index>& stack) {
  stack.clear();
  for (size_t i = 0; i < n; ++i) {
    const Index v = begin[i];
    if (!stack.empty() && stack.back() == v) continue;
    stack.push_back(v);
  }
  while (stack.size() > 1 && stack.front() == stack.back()) stack.pop_back();
  // Look for a non-consecutive repeat; common polygons have none, so test before copying.
  bool repeated = false;
  if (stack.size() > 3) {
    for (size_t i = 0; i < stack.size() && !repeated; ++i)
      for (size_t j = i + 1; j < stack.size(); ++j)
        if (stack[i] == stack[j]) {
          repeated = true;
          break;
        }
  }
  auto emit = [&](const Index* p, size_t k) {
    if (k < 3) {
      ++report.dropped_degenerate_faces;
      return;
    }
    out.verts.insert(out.verts.end(), p, p + k);
    out.offsets.push_back(static_cast<Index>(out.verts.size()));
  };
  if (!repeated) {
    emit(stack.data(), stack.size());
    return;
  }
  ++report.split_pinched_faces;
  std::vector<Index> path;
  for (Index v : stack) {
    auto it = std::find(path.begin(), path.end(), v);
    if (it != path.end()) {
      emit(&*it, static_cast<size_t>(path.end() - it));
      path.erase(it + 1, path.end());
    } else {
      path.push_back(v);
    }
  }
  emit(path.data(), path.size());
}

// Sorted copy of a face's vertices, for comparing vertex sets.
bool same_vertex_set(const CleanFaces& faces, size_t a, size_t b) {
  if (faces.degree(a) != faces.degree(b)) return false;
  std::vector<Index> va(faces.verts.begin() + faces.offsets[a], faces.verts.begin() + faces.offsets[a + 1]);
  std::vector<Index> vb(faces.verts.begin() + faces.offsets[b], faces.verts.begin() + faces.offsets[b + 1]);
  std::sort(va.begin(), va.end());
  std::sort(vb.begin(), vb.end());
  return va == vb;
}

// Corner c of face f is the directed edge from[c] -> to[c], from[c] being the face's vertex c.
struct Corners {
  std::vector<Index> face_of;  // corner -> face
  const std::vector<Index>& from;
  std::vector<Index> to;
};

Corners make_corners(const CleanFaces& faces) {
  Corners c{{}, faces.verts, {}};
  const size_t n = faces.verts.size();
  c.face_of.resize(n);
  c.to.resize(n);
  for (size_t f = 0; f < faces.size(); ++f) {
    const Index b = faces.offsets[f], e = faces.offsets[f + 1];
    for (Index i = b; i < e; ++i) {
      c.face_of[i] = static_cast<Index>(f);
      c.to[i] = faces.verts[i + 1 == e ? b : i + 1];
    }
  }
  return c;
}

// Groups corners by undirected edge. mate[c] is the other corner of c's edge when exactly two
// corners share it, else kInvalid. Calls on_group(first, last) for every group of two or more.
template <class OnGroup>
std::vector<Index> pair_corners(const Corners& corners, size_t num_vertices, OnGroup&& on_group) {
  const size_t n = corners.from.size();
  // Counting sort of corners by the smaller endpoint, carrying the larger one along.
  std::vector<Index> start(num_vertices + 1, 0);
  for (size_t c = 0; c < n; ++c) ++start[std::min(corners.from[c], corners.to[c]) + 1];
  for (size_t v = 0; v < num_vertices; ++v) start[v + 1] += start[v];
  struct Entry {
    Index larger, corner;
  };
  std::vector<Entry> order(n);
  {
    std::vector<Index> fill(start.begin(), start.end() - 1);
    for (size_t c = 0; c < n; ++c) {
      const Index a = corners.from[c], b = corners.to[c];
      order[fill[std::min(a, b)]++] = {std::max(a, b), static_cast<Index>(c)};
    }
  }
  std::vector<Index> mate(n, kInvalid);
  std::vector<Index> group;
  auto before = [](const Entry& x, const Entry& y) {
    return x.larger < y.larger || (x.larger == y.larger && x.corner < y.corner);
  };
  for (size_t v = 0; v < num_vertices; ++v) {
    if (start[v + 1] - start[v] < 2) continue;  // no edge shared here (and no pointer into an empty buffer)
    Entry* b = order.data() + start[v];
    Entry* e = order.data() + start[v + 1];
    // Buckets hold a vertex's edges to higher-numbered neighbours: a handful, so insertion sort.
    if (e - b > 16)
      std::sort(b, e, before);
    else
      for (Entry* i = b + 1; i < e; ++i)
        for (Entry* j = i; j > b && before(*j, *(j - 1)); --j) std::swap(*j, *(j - 1));
    for (Entry* g = b; g != e;) {
      Entry* h = g + 1;
      while (h != e && h->larger == g->larger) ++h;
      if (h - g == 2) {
        mate[g[0].corner] = g[1].corner;
        mate[g[1].corner] = g[0].corner;
      }
      if (h - g >= 2) {
        group.clear();
        for (Entry* k = g; k != h; ++k) group.push_back(k->corner);
        on_group(group);
      }
      g = h;
    }
  }
  return mate;
}

}  // namespace

// The build of a mesh from a polygon soup, one step per repair. The steps run in this order, each
// on what the previous one left: points welded, faces cleaned, edges paired (duplicate faces
// dropped), faces oriented, halfedges made, non-manifold vertices split, boundary loops linked.
class MeshFromSoup {
 public:
  MeshFromSoup(const PolygonSoup& soup, bool points_distinct) : soup(soup), points_distinct(points_distinct) {}

  Mesh build(BuildReport* report_out) {
    check_points_finite();
    // When no point merges, the soup's own faces are the cleaned faces, unless a face repeats a
    // corner or names a vertex that does not exist, which the direct build refuses too: so on a
    // triangle soup it runs on the soup's faces. On a large soup it runs on a second thread while
    // the points are welded (two memory-bound passes that take about as long), and is kept if no
    // point merged or if it is closed (see kept_coincident_vertices). When points merged, any soup
    // whose faces close up as given is built as given.
    const bool has_normals = soup.normals.size() == soup.points.size() && !soup.points.empty();
    const bool triangles = soup.face_vertices.size() == 3 * soup.num_faces();
    std::optional<Mesh> direct;
    if (triangles && !has_normals && soup.points.size() >= kOverlappedWeldPoints) {
      std::vector<Vec3> points = soup.points;
      std::exception_ptr failure;
      std::thread other([&] {
        try {
          direct = Mesh::build_oriented_manifold(points, soup.face_offsets, soup.face_vertices, /*closed=*/false);
        } catch (...) {
          failure = std::current_exception();
        }
      });
      try {
        weld_duplicate_points();
      } catch (...) {
        other.join();
        throw;
      }
      other.join();
      if (failure) std::rethrow_exception(failure);
    } else {
      weld_duplicate_points();
      if (report.merged_duplicate_vertices == 0) {
        if (triangles && !has_normals)
          direct = Mesh::build_oriented_manifold(mesh.positions_, soup.face_offsets, soup.face_vertices,
                                                 /*closed=*/false);
      } else if (every_vertex_in_corners(triangles ? 3 : 2)) {
        std::vector<Vec3> points = soup.points;
        direct = Mesh::build_oriented_manifold(points, soup.face_offsets, soup.face_vertices, /*closed=*/true);
      }
    }
    // Points merged, a closed manifold as given is kept as given (see kept_coincident_vertices):
    // what meshpro writes after splitting a non-manifold edge and closing the mesh up reads back
    // closed.
    if (direct && (report.merged_duplicate_vertices == 0 || direct->is_closed())) {
      BuildReport as_given;
      as_given.kept_coincident_vertices = report.merged_duplicate_vertices;
      if (has_normals) direct->set_vertex_normals(soup.normals);
      if (report_out) *report_out = as_given;
      return std::move(*direct);
    }
    clean_faces();
    // Most files need no repair past welding: an oriented manifold of triangles, closed or not, is
    // built directly, the same mesh the steps below would make, in half their time. (Polygons take
    // the steps: two polygons on the same vertices in different orders are duplicates the direct
    // build misses.)
    if (report.dropped_degenerate_faces == 0 && report.split_pinched_faces == 0 && file_normals.empty() &&
        faces.verts.size() == 3 * faces.size()) {
      std::optional<Mesh> welded =
          Mesh::build_oriented_manifold(mesh.positions_, faces.offsets, faces.verts, /*closed=*/false);
      if (welded) {
        if (report_out) *report_out = report;
        return std::move(*welded);
      }
    }
    pair_edges_dropping_duplicate_faces();
    orient_faces();
    make_halfedges();
    split_nonmanifold_vertices();
    link_boundary_loops();
    if (!file_normals.empty()) mesh.set_vertex_normals(std::move(file_normals));
    if (report_out) *report_out = report;
    return std::move(mesh);
  }

 private:
  void check_points_finite() const {
    for (size_t i = 0; i < soup.points.size(); ++i)
      if (!is_finite(soup.points[i])) throw InputError("vertex " + std::to_string(i) + " has a non-finite coordinate");
  }

  // Whether every vertex a face uses is a corner of at least `fewest` faces, as in any closed mesh
  // (three for triangles, two for polygons, where a vertex may sit on the edge between two): a
  // cheap test that rules out a soup of separate faces before building it as given.
  bool every_vertex_in_corners(uint8_t fewest) const {
    std::vector<uint8_t> uses(soup.points.size(), 0);
    for (const uint32_t v : soup.face_vertices) {
      if (v >= uses.size()) return false;  // the steps below name the face
      if (uses[v] < fewest) ++uses[v];
    }
    return std::none_of(uses.begin(), uses.end(), [fewest](uint8_t n) { return n > 0 && n < fewest; });
  }

  // Merges exact-duplicate points (the first occurrence wins, so order is kept).
  void weld_duplicate_points() {
    const size_t np = soup.points.size();
    remap.resize(np);
    if (points_distinct) {
      for (size_t i = 0; i < np; ++i) remap[i] = static_cast<Index>(i);
      mesh.positions_ = soup.points;
    } else {
      PointWelder welder(np);
      for (size_t i = 0; i < np; ++i) {
        const Index j = welder.find_or_insert(soup.points, soup.points[i], static_cast<Index>(i));
        remap[i] = j;
        if (j != i) ++report.merged_duplicate_vertices;
      }
      std::vector<Index> compact(np, kInvalid);
      mesh.positions_.reserve(np - report.merged_duplicate_vertices);
      for (size_t i = 0; i < np; ++i) {
        if (remap[i] == i) {
          compact[i] = static_cast<Index>(mesh.positions_.size());
          mesh.positions_.push_back(soup.points[i]);
        }
      }
      for (size_t i = 0; i < np; ++i) remap[i] = compact[remap[i]];
    }
    if (soup.normals.size() == np && np > 0) {
      file_normals.resize(mesh.positions_.size());
      for (size_t i = 0; i < np; ++i) file_normals[remap[i]] = soup.normals[i];
    }
  }

  // Maps faces to the merged vertices, drops degenerate ones and splits pinched ones.
  void clean_faces() {
    const size_t np = soup.points.size();
    faces.offsets.reserve(soup.num_faces() + 1);
    faces.verts.reserve(soup.face_vertices.size());
    {
      std::vector<Index> mapped, stack;
      for (size_t f = 0; f < soup.num_faces(); ++f) {
        const uint32_t b = soup.face_offsets[f], e = soup.face_offsets[f + 1];
        mapped.resize(e - b);
        for (uint32_t i = b; i < e; ++i) {
          const uint32_t v = soup.face_vertices[i];
          if (v >= np)
            throw InputError("face " + std::to_string(f) + " uses vertex " + std::to_string(v) +
                             " but there are only " + std::to_string(np) + " vertices");
          mapped[i - b] = remap[v];
        }
        clean_polygon(mapped.data(), mapped.size(), faces, report, stack);
      }
    }
    nv = mesh.positions_.size();
  }

  // Pairs corners along edges, and drops faces that repeat an earlier face's vertex set.
  void pair_edges_dropping_duplicate_faces() {
    corners.emplace(make_corners(faces));
    Corners& corner = *corners;
    std::vector<char> duplicate(faces.size(), 0);
    size_t num_duplicates = 0, num_nonmanifold_edges = 0;
    // Cheap order-independent signatures reject almost every pair before the exact set comparison.
    auto signature = [&](Index f) {
      uint64_t sum = 0, mix = 0;
      for (Index i = faces.offsets[f]; i < faces.offsets[f + 1]; ++i) {
        sum += faces.verts[i];
        mix ^= uint64_t{faces.verts[i]} * 0x9E3779B97F4A7C15ull;
      }
      return std::make_pair(sum + (uint64_t{faces.degree(f)} << 40), mix);
    };
    auto inspect_group = [&](const std::vector<Index>& group) {
      // Edges of more than two faces stay unpaired: every such face gets its own copy of the edge.
      if (group.size() > 2) ++num_nonmanifold_edges;
      for (size_t i = 0; i < group.size(); ++i)
        for (size_t j = i + 1; j < group.size(); ++j) {
          const Index fa = corner.face_of[group[i]], fb = corner.face_of[group[j]];
          const Index later = std::max(fa, fb);
          if (fa != fb && !duplicate[later] && !duplicate[std::min(fa, fb)] && signature(fa) == signature(fb) &&
              same_vertex_set(faces, fa, fb)) {
            duplicate[later] = 1;
            ++num_duplicates;
          }
        }
    };
    mate = pair_corners(corner, nv, inspect_group);
    if (num_duplicates > 0) {
      report.dropped_duplicate_faces = num_duplicates;
      CleanFaces kept;
      for (size_t f = 0; f < faces.size(); ++f) {
        if (duplicate[f]) continue;
        kept.verts.insert(kept.verts.end(), faces.verts.begin() + faces.offsets[f],
                          faces.verts.begin() + faces.offsets[f + 1]);
        kept.offsets.push_back(static_cast<Index>(kept.verts.size()));
      }
      faces = std::move(kept);
      corner.face_of.clear();
      corner.to.clear();
      Corners rebuilt = make_corners(faces);
      corner.face_of = std::move(rebuilt.face_of);
      corner.to = std::move(rebuilt.to);
      num_nonmanifold_edges = 0;
      mate = pair_corners(corner, nv, [&](const std::vector<Index>& group) {
        if (group.size() > 2) ++num_nonmanifold_edges;
      });
    }
    report.split_nonmanifold_edges = num_nonmanifold_edges;
  }

  // Orients consistently by breadth-first search over paired edges; cuts edges that cannot agree.
  void orient_faces() {
    const Corners& corner = *corners;
    const size_t nf = faces.size();
    flipped.assign(nf, 0);
    std::vector<char> visited(nf, 0);
    auto direction = [&](Index c) { return (corner.from[c] < corner.to[c]) != (flipped[corner.face_of[c]] != 0); };
    {
      std::vector<Index> queue;
      for (size_t seed = 0; seed < nf; ++seed) {
        if (visited[seed]) continue;
        visited[seed] = 1;
        queue.assign(1, static_cast<Index>(seed));
        for (size_t q = 0; q < queue.size(); ++q) {
          const Index f = queue[q];
          for (Index c = faces.offsets[f]; c < faces.offsets[f + 1]; ++c) {
            const Index m = mate[c];
            if (m == kInvalid) continue;
            const Index g = corner.face_of[m];
            if (!visited[g]) {
              visited[g] = 1;
              flipped[g] = 0;
              if (direction(m) == direction(c)) flipped[g] = 1;
              queue.push_back(g);
            } else if (direction(m) == direction(c)) {
              mate[c] = mate[m] = kInvalid;
              ++report.cut_nonorientable_edges;
            }
          }
        }
      }
      for (size_t f = 0; f < nf; ++f) report.flipped_faces += flipped[f];
    }
  }

  // A halfedge pair per paired edge, and a pair (inner, boundary) per unpaired corner.
  void make_halfedges() {
    const Corners& corner = *corners;
    const size_t nf = faces.size();
    const size_t ncorners = corner.from.size();
    // Each corner's halfedge, computed in place over `mate` (fresh pages are costly; mate[c] is
    // read before corner c's slot is written, and mate[m] only after m's partner c is done).
    std::vector<char> paired(ncorners, 0);
    for (size_t c = 0; c < ncorners; ++c) paired[c] = mate[c] != kInvalid;
    std::vector<Index>& corner_halfedge = mate;
    size_t nh = 0;
    {
      size_t& next_halfedge = nh;
      for (size_t c = 0; c < ncorners; ++c) {
        if (paired[c] == 2) continue;  // already given the odd halfedge of its pair
        const Index m = mate[c];
        corner_halfedge[c] = static_cast<Index>(next_halfedge);
        if (paired[c]) {
          corner_halfedge[m] = static_cast<Index>(next_halfedge + 1);
          paired[m] = 2;
        }
        next_halfedge += 2;
      }
    }
    mesh.to_vertex_.assign(nh, kInvalid);
    mesh.next_.assign(nh, kInvalid);
    mesh.prev_.assign(nh, kInvalid);
    mesh.face_.assign(nh, kInvalid);
    mesh.face_halfedge_.resize(nf);
    for (size_t f = 0; f < nf; ++f) {
      const Index b = faces.offsets[f], e = faces.offsets[f + 1], n = e - b;
      const bool flip = flipped[f];
      for (Index i = 0; i < n; ++i) {
        const Index c = b + i;
        const Index h = corner_halfedge[c];
        const Index tail = flip ? corner.to[c] : corner.from[c];
        const Index head = flip ? corner.from[c] : corner.to[c];
        mesh.to_vertex_[h] = head;
        if (!paired[c]) mesh.to_vertex_[h ^ 1u] = tail;  // boundary twin
        mesh.face_[h] = static_cast<Index>(f);
        // Unflipped: corner i is followed by corner i+1. Flipped: by corner i-1.
        const Index nc = flip ? (i == 0 ? e - 1 : c - 1) : (i + 1 == n ? b : c + 1);
        mesh.next_[h] = corner_halfedge[nc];
        mesh.prev_[corner_halfedge[nc]] = h;
      }
      // Start the face at the halfedge ending in its first listed vertex, so iteration
      // reproduces the file's vertex order (rotated for flipped faces).
      mesh.face_halfedge_[f] = flip ? corner_halfedge[b] : corner_halfedge[e - 1];
    }
  }

  // Gives each fan of faces around a vertex its own vertex.
  void split_nonmanifold_vertices() {
    const size_t nh = mesh.to_vertex_.size();
    {
      std::vector<Index> out_start(nv + 1, 0);
      for (size_t h = 0; h < nh; ++h)
        if (mesh.face_[h] != kInvalid) ++out_start[mesh.to_vertex_[h ^ 1u] + 1];
      for (size_t v = 0; v < nv; ++v) out_start[v + 1] += out_start[v];
      std::vector<Index> outgoing(out_start[nv]);
      {
        std::vector<Index> fill(out_start.begin(), out_start.end() - 1);
        for (size_t h = 0; h < nh; ++h)
          if (mesh.face_[h] != kInvalid) outgoing[fill[mesh.to_vertex_[h ^ 1u]]++] = static_cast<Index>(h);
      }
      std::vector<char> seen(nh, 0);
      std::vector<Index> fan;
      for (size_t v = 0; v < nv; ++v) {
        bool first_fan = true;
        for (Index k = out_start[v]; k < out_start[v + 1]; ++k) {
          const Index start = outgoing[k];
          if (seen[start]) continue;
          // Walk backwards to the start of an open fan (or all the way round a closed one).
          Index h = start;
          while (true) {
            const Index in = mesh.prev_[h];  // ends at v
            if (mesh.face_[in ^ 1u] == kInvalid) break;
            const Index back = in ^ 1u;  // outgoing from v in the neighbouring face
            if (back == start) break;
            h = back;
          }
          fan.clear();
          Index g = h;
          while (true) {
            fan.push_back(g);
            seen[g] = 1;
            const Index opp = g ^ 1u;
            if (mesh.face_[opp] == kInvalid) break;
            g = mesh.next_[opp];
            if (g == h) break;
          }
          if (first_fan) {
            first_fan = false;
            continue;
          }
          const Index copy = static_cast<Index>(mesh.positions_.size());
          mesh.positions_.push_back(mesh.positions_[v]);
          if (!file_normals.empty()) file_normals.push_back(file_normals[v]);
          ++report.split_nonmanifold_vertices;
          for (Index fh : fan) {
            mesh.to_vertex_[fh ^ 1u] = copy;
            mesh.to_vertex_[mesh.prev_[fh]] = copy;
          }
        }
      }
    }
  }

  // Links boundary halfedges into loops and chooses each vertex's outgoing halfedge.
  void link_boundary_loops() {
    const size_t nh = mesh.to_vertex_.size();
    const size_t nv_final = mesh.positions_.size();
    mesh.vertex_halfedge_.assign(nv_final, kInvalid);
    for (size_t h = 0; h < nh; ++h)
      if (mesh.face_[h] == kInvalid) mesh.vertex_halfedge_[mesh.to_vertex_[h ^ 1u]] = static_cast<Index>(h);
    for (size_t h = 0; h < nh; ++h) {
      if (mesh.face_[h] != kInvalid) continue;
      const Index nxt = mesh.vertex_halfedge_[mesh.to_vertex_[h]];
      mesh.next_[h] = nxt;
      mesh.prev_[nxt] = static_cast<Index>(h);
    }
    for (size_t h = 0; h < nh; ++h) {
      const Index v = mesh.to_vertex_[h ^ 1u];
      if (mesh.vertex_halfedge_[v] == kInvalid) mesh.vertex_halfedge_[v] = static_cast<Index>(h);
    }
  }

  const PolygonSoup& soup;
  const bool points_distinct;
  BuildReport report;
  Mesh mesh;
  std::vector<Index> remap;        // soup point -> merged vertex
  std::vector<Vec3> file_normals;  // per merged vertex, when the soup has normals
  size_t nv = 0;                   // merged vertices
  CleanFaces faces;
  std::optional<Corners> corners;
  std::vector<Index> mate;    // each corner's partner across its edge, or kInvalid
  std::vector<char> flipped;  // per face
};

Mesh Mesh::from_soup(const PolygonSoup& soup, BuildReport* report, bool points_distinct) {
  return MeshFromSoup(soup, points_distinct).build(report);
}

}  // namespace meshpro
