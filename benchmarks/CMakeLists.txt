# Benchmark programs: meshpro against the peers (CGAL, OpenMesh, OpenVDB), linked only here.
find_package(OpenMesh CONFIG REQUIRED)

add_library(meshpro_bench_harness STATIC harness.cpp inputs.cpp)
target_link_libraries(meshpro_bench_harness PUBLIC meshpro_approx meshpro_process)
target_compile_options(meshpro_bench_harness PRIVATE ${MESHPRO_WARNINGS})

add_executable(bench_io bench_io.cpp)
target_link_libraries(bench_io PRIVATE meshpro_bench_harness CGAL::CGAL OpenMeshCore)

add_executable(bench_ops bench_ops.cpp)
target_link_libraries(bench_ops PRIVATE meshpro_bench_harness CGAL::CGAL OpenMeshCore OpenMeshTools)

add_executable(bench_simplify bench_simplify.cpp)
target_link_libraries(bench_simplify PRIVATE meshpro_bench_harness CGAL::CGAL Eigen3::Eigen)

# The peers' templates are the slowest code to compile: three translation units, so that they
# compile side by side (bench_peers.h).
add_executable(bench_peers bench_peers.cpp bench_peers_repairs.cpp bench_peers_voxel.cpp)
include(CGAL_TBB_support)  # CGAL's parallel self-intersection search, in the checked CGAL union
target_compile_options(bench_peers PRIVATE -Wno-maybe-uninitialized)  # as exact/: CGAL's own headers trip it
target_link_libraries(bench_peers PRIVATE meshpro_bench_harness meshpro_exact meshpro_voxel CGAL::CGAL CGAL::TBB_support Eigen3::Eigen OpenVDB::openvdb TBB::tbb)
target_compile_definitions(bench_peers PRIVATE MESHPRO_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")

add_executable(bench_report bench_report.cpp)
target_compile_options(bench_report PRIVATE ${MESHPRO_WARNINGS})

if(MESHPRO_BUILD_TESTS)
  # Keeps the benchmarks building and running; no timing is asserted.
  add_test(NAME benchmarks_quick
           COMMAND ${CMAKE_COMMAND} -E env MESHPRO_BUILD_DIR=${PROJECT_BINARY_DIR}
                   bash ${CMAKE_CURRENT_SOURCE_DIR}/run.sh --quick --out ${PROJECT_BINARY_DIR}/benchmarks-quick)
  set_tests_properties(benchmarks_quick PROPERTIES LABELS benchmarks TIMEOUT 600)
endif()
