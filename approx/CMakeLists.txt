# The shared double-precision mesh, file formats and double-precision operations.
# Depends on nothing else of ours, and on neither CGAL nor OpenVDB.
add_library(meshpro_approx STATIC
  analysis.cpp
  file_io.cpp
  io.cpp
  io_height_field.cpp
  io_obj.cpp
  io_off.cpp
  io_ply.cpp
  io_ray.cpp
  io_stl.cpp
  memory_policy.cpp
  mesh.cpp
  parametric.cpp
  edge_queue.cpp
  editable_mesh.cpp
  erosion.cpp
  crack_fixing.cpp
  filters.cpp
  primitives.cpp
  progress.cpp
  procedural.cpp
  remeshing.cpp
  simplification.cpp
  subdivision.cpp
  text_scanner.cpp
  transform.cpp
  warps.cpp
  winding_number.cpp
)
target_include_directories(meshpro_approx PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(meshpro_approx PRIVATE ${MESHPRO_WARNINGS})
target_link_libraries(meshpro_approx PRIVATE PkgConfig::STB)
