#pragma once
// Narrow-band signed level sets of our mesh on OpenVDB: rasterized through an adapter that reads
// the mesh in place, combined by CSG, and turned back into a closed, manifold mesh.
#include <cstddef>
#include <memory>
#include <string>

#include "approx/common/boolean_op.h"
#include "approx/mesh/mesh.h"

namespace meshpro::voxel {

// How a level set's inside was decided.
enum class Signing {
  FloodFill,      // closed input: everything the outside cannot reach (OpenVDB's rule)
  WindingNumber,  // input with boundary edges: generalized winding number of at least 1/2
};
const char* signing_name(Signing signing);

struct LevelSetOptions {
  double voxel_size = 0;       // voxel edge, absolute units
  double exterior_band = 3;    // narrow-band width outside the surface, in voxels
  double interior_band = 3;    // and inside it
  std::string progress_label;  // shown on a terminal while rasterizing ("" for none)
};

struct ExtractionOptions {
  double isovalue = 0;       // world units: the surface at this signed distance
  double adaptivity = 0;     // 0: one polygon per surface cell; up to 1: merges flat regions
  bool triangulate = false;  // split quads along their shorter diagonal
};

struct ExtractionReport {
  size_t split_vertices = 0;   // pinched vertices split apart
  size_t boundary_edges = 0;   // of the isosurface; 0 when it is closed
  size_t dropped_slivers = 0;  // components enclosing less than a quarter voxel, dropped
  double volume = 0;           // enclosed by the surface (slivers enclose next to nothing)
  BuildReport build;           // what building the mesh from OpenVDB's polygons repaired
};

class LevelSet {
 public:
  // A closed mesh (every edge with two faces; self-intersecting or several overlapping shells
  // allowed) is signed by flood fill from the outside, where the union of the shells is inside,
  // and the winding number settles the voxels where that disagrees with their nearest polygon.
  // A mesh with boundary edges (holes, cracks, loose patches) is signed by its winding number,
  // which closes gaps up to a few voxels wide. Throws PreconditionError for a non-positive voxel
  // size, a mesh without faces, or a grid too large for OpenVDB's integer coordinates.
  LevelSet(const Mesh& mesh, const LevelSetOptions& options);
  ~LevelSet();
  LevelSet(LevelSet&&) noexcept;
  LevelSet& operator=(LevelSet&&) noexcept;

  Signing signing() const;
  // Voxels of a flood-filled level set whose sign the winding number corrected: the air of
  // crevices, and of cavities behind necks, too narrow for OpenVDB's flood from the outside to enter.
  size_t resigned_voxels() const;
  double voxel_size() const;
  size_t active_voxels() const;
  double volume() const;  // of the solid, measured on the level set

  // this = this OP other, in place; `other` is left empty. Both must share the voxel size.
  void combine(LevelSet& other, BooleanOp op);

  // The isosurface, outward-oriented. Vertices where it pinches (several fans at one vertex) are
  // split. It is closed unless the band failed to cover a sign change (`boundary_edges` > 0):
  // a winding-number sign that flips across a hole wider than the band, or a non-orientable input.
  Mesh extract(const ExtractionOptions& options, ExtractionReport* report = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The peak memory, in bytes, of rasterizing `mesh` at this voxel size with this total band width
// (exterior + interior, in voxels), estimated from the mesh's area.
double estimated_level_set_bytes(const Mesh& mesh, double voxel_size, double band_voxels);
// Memory this process may still use, in bytes: the smallest of the machine's available memory,
// the cgroup's limit, and MESHPRO_MEMORY_LIMIT_MB (megabytes) when that is set.
double available_memory_bytes();

}  // namespace meshpro::voxel
