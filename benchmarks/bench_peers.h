#pragma once
// bench_peers' parts, one translation unit each: the peers' templates (CGAL's exact kernel and Nef
// polyhedra, its repairs, OpenVDB) are the slowest code of the project to compile, and apart they
// compile side by side.
#include <string>

#include "approx/common/boolean_op.h"
#include "approx/mesh/mesh.h"
#include "harness.h"

namespace meshpro::exact {
class ExactMesh;
}

namespace meshpro::bench {

// exact::round_to_mesh, its seconds added to `rounding_seconds` (the part of an exact row's time
// that the rounding's share reports).
Mesh rounded_and_timed(exact::ExactMesh&& mesh, const std::string& op, double& rounding_seconds);

// A boolean of a and b: meshpro's exact path against CGAL's corefinement on the exact kernel; for
// the union, with `union_variants`, also meshpro without its checks, CGAL from doubles to doubles,
// checked as meshpro is, with the inexact-constructions kernel, and Nef polyhedra if asked.
void bench_exact_boolean(const Options& options, const std::string& input, const Mesh& a, const Mesh& b, BooleanOp op,
                         bool with_nef, bool union_variants);
const char* operation_name(BooleanOp op);

// The voxel union of two unit spheres against OpenVDB's mesh -> level set -> CSG -> mesh called
// directly, at r/128 and (full mode) r/256.
void bench_voxel_union(const Options& options, const std::string& input, const Mesh& a, const Mesh& b);

// Crop and cap, stitching a seam and filling a hole on a unit sphere, against CGAL's clip,
// stitch_borders and triangulate_refine_and_fair_hole.
void bench_repairs(const Options& options, const std::string& input, const Mesh& sphere);

}  // namespace meshpro::bench
