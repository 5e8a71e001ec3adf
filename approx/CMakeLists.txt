# The shared double-precision mesh, file formats and double-precision operations, one folder per
# kind (see docs/layout.md). Depends on nothing else of ours, and on neither CGAL nor OpenVDB.
add_library(meshpro_approx STATIC
  analysis/components.cpp
  analysis/mesh_report.cpp
  analysis/normals_curvature.cpp
  analysis/reversed_copies.cpp
  analysis/winding_number.cpp
  common/progress.cpp
  filters/smooth_sharpen_bilateral.cpp
  io/file_access.cpp
  io/height_field_format.cpp
  io/mesh_io.cpp
  io/obj_format.cpp
  io/off_format.cpp
  io/ply_format.cpp
  io/ray_format.cpp
  io/stl_format.cpp
  io/text_scanner.cpp
  mesh/mesh.cpp
  mesh/mesh_append.cpp
  mesh/mesh_editing.cpp
  mesh/manifold_build.cpp
  mesh/mesh_from_soup.cpp
  mesh/overlapping_boxes.cpp
  remeshing/edge_split_collapse.cpp
  remeshing/face_split_star.cpp
  remeshing/quadric_simplification.cpp
  remeshing/truncate_bevel.cpp
  remeshing/vertex_cluster.cpp
  subdivision/loop_catmull_clark.cpp
  surfaces/bezier_bspline.cpp
  surfaces/primitive_shapes.cpp
  surfaces/revolution_sweep.cpp
  warps/noise_inflate_twist.cpp
  warps/translate_scale_rotate.cpp
)
target_include_directories(meshpro_approx PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(meshpro_approx PRIVATE ${MESHPRO_WARNINGS})
target_link_libraries(meshpro_approx PRIVATE PkgConfig::STB)
