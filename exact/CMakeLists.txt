# Exact-kernel operations (CGAL on GMP/MPFR). Headers mention only our mesh and option types;
# CGAL's templates stay in these few translation units so the build stays fast on two cores.
add_library(meshpro_exact STATIC
  self_intersections.cpp
  volume.cpp
)
target_compile_options(meshpro_exact PRIVATE ${MESHPRO_WARNINGS})
target_link_libraries(meshpro_exact PUBLIC meshpro_approx PRIVATE CGAL::CGAL)
