#pragma once
// A polygon mesh with exact coordinates (CGAL's exact kernel on GMP rationals): the state that
// consecutive exact operations hand to one another, so that `-union a -subtract b -crop ...` rounds
// to double only once, at the end. Its one way back to doubles is exact/rounding.h's round_to_mesh.
#include <memory>
#include <string>

#include "approx/mesh/mesh.h"
#include "approx/mesh/polygon_soup.h"

namespace meshpro::exact {

class ExactMesh {
 public:
  ExactMesh();
  // The double coordinates taken exactly. `triangulate` fans every polygon (as the rest of meshpro
  // triangulates), which booleans and self-intersection removal need.
  explicit ExactMesh(const Mesh& mesh, bool triangulate = false);
  // The same, taking the mesh instead of copying it.
  explicit ExactMesh(Mesh&& mesh);
  ExactMesh(const ExactMesh& other);
  ExactMesh(ExactMesh&& other) noexcept;
  ExactMesh& operator=(const ExactMesh& other);
  ExactMesh& operator=(ExactMesh&& other) noexcept;
  ~ExactMesh();

  size_t num_vertices() const;
  size_t num_edges() const;
  size_t num_faces() const;
  bool empty() const { return num_faces() == 0; }
  bool is_closed() const;
  bool is_triangle_mesh() const;

  // Whether the faces are known not to intersect one another (checked, or the result of an
  // operation that guarantees it); rounding must then not introduce any.
  bool free_of_self_intersections = false;

  struct Impl;
  Impl& impl() { return *impl_; }
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// The faces as a file gave them, for the exact arrangement (booleans, -fixintersections), which
// welds equal points itself and reads meaning from the faces alone: the reader's repairs (a
// duplicate face dropped, a non-manifold edge split) can open a surface that the file's faces
// close in the winding sense. Each polygon gets its own corners, fanned into triangles, so any
// soup is a valid mesh; nothing but the arrangement should take it.
ExactMesh exact_faces_as_given(const PolygonSoup& soup);

// An exact rational number, for checks that must not round (volume identities).
class ExactScalar {
 public:
  ExactScalar();
  explicit ExactScalar(double value);
  ExactScalar operator+(const ExactScalar& other) const;
  ExactScalar operator-(const ExactScalar& other) const;
  bool operator==(const ExactScalar& other) const;
  bool operator!=(const ExactScalar& other) const { return !(*this == other); }
  double to_double() const;
  int sign() const;

  struct Impl;
  explicit ExactScalar(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

// The signed volume enclosed by the faces (fan-triangulated), exactly. Meaningful when closed.
ExactScalar exact_volume(const ExactMesh& mesh);

}  // namespace meshpro::exact
