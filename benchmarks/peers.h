#pragma once
// The peer libraries' mesh types, as the benchmarks call them directly.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/CatmullClarkT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>
#include <vector>

#include "approx/mesh/mesh.h"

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

// Our mesh in the peers' structures, vertex for vertex and face for face (any CGAL Surface_mesh:
// the inexact-constructions kernel's by default).
template <class TM = CgalMesh>
TM to_cgal(const Mesh& m) {
  TM c;
  c.reserve(static_cast<typename TM::size_type>(m.num_vertices()), static_cast<typename TM::size_type>(m.num_edges()),
            static_cast<typename TM::size_type>(m.num_faces()));
  for (const Vec3& p : m.positions()) c.add_vertex(typename TM::Point(p.x, p.y, p.z));
  std::vector<typename TM::Vertex_index> face;
  for (Index f = 0; f < m.num_faces(); ++f) {
    face.clear();
    m.for_each_face_halfedge(f, [&](Index h) { face.push_back(typename TM::Vertex_index(m.to_vertex(h))); });
    c.add_face(face);
  }
  return c;
}

template <class OM>
OM to_openmesh(const Mesh& m) {
  OM o;
  std::vector<typename OM::VertexHandle> vh;
  vh.reserve(m.num_vertices());
  for (const Vec3& p : m.positions()) vh.push_back(o.add_vertex({p.x, p.y, p.z}));
  std::vector<typename OM::VertexHandle> face;
  for (Index f = 0; f < m.num_faces(); ++f) {
    face.clear();
    m.for_each_face_halfedge(f, [&](Index h) { face.push_back(vh[m.to_vertex(h)]); });
    o.add_face(face);
  }
  return o;
}

// Runs `steps` steps of an OpenMesh uniform subdivider (LoopT, CatmullClarkT) on `mesh`.
template <template <class, class> class Subdivider, class OM>
void openmesh_subdivide(OM& mesh, int steps) {
  Subdivider<OM, double> subdivider;
  subdivider.attach(mesh);
  subdivider(static_cast<size_t>(steps));
  subdivider.detach();
}

}  // namespace meshpro::bench
