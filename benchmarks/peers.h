#pragma once
// The peer libraries' mesh types, as the benchmarks call them directly.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace meshpro::bench {

using CgalKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalMesh = CGAL::Surface_mesh<CgalKernel::Point_3>;

// Double-precision points, as ours, so neither side pays for a conversion the other skips.
struct OpenMeshTraits : public OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
using OpenMeshPoly = OpenMesh::PolyMesh_ArrayKernelT<OpenMeshTraits>;
using OpenMeshTri = OpenMesh::TriMesh_ArrayKernelT<OpenMeshTraits>;

}  // namespace meshpro::bench
