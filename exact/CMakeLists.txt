# Exact-kernel operations (CGAL on GMP/MPFR). Headers mention only our mesh and option types;
# CGAL's templates stay in these few translation units so the build stays fast on two cores.
add_library(meshpro_exact STATIC
  boolean.cpp
  crack_fixing.cpp
  crop.cpp
  exact_mesh.cpp
  hole_filling.cpp
  cell_labelling.cpp
  mesh_arrangement.cpp
  rounding.cpp
  rounding_check.cpp
  self_intersection_removal.cpp
  self_intersections.cpp
  solid_mesh_building.cpp
  volume.cpp
)
# CGAL's own headers trip GCC 12's maybe-uninitialized analysis.
target_compile_options(meshpro_exact PRIVATE ${MESHPRO_WARNINGS} -Wno-maybe-uninitialized)
target_link_libraries(meshpro_exact PUBLIC meshpro_approx PRIVATE CGAL::CGAL CGAL::Eigen3_support)
if(MESHPRO_FUZZ)
  # The fuzz targets reach exact/ only by linking the registry and never run it; instrumenting or
  # optimizing CGAL's templates would cost minutes of build and find nothing the parsers' fuzzing
  # looks for.
  target_compile_options(meshpro_exact PRIVATE -fno-sanitize=all -g0 -O0)
endif()
