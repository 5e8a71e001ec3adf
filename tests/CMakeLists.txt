find_package(GTest REQUIRED)
include(GoogleTest)

set(MESHPRO_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

function(meshpro_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_compile_options(${name} PRIVATE ${MESHPRO_WARNINGS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    MESHPRO_TEST_DATA="${MESHPRO_TEST_DATA}"
    MESHPRO_TEST_VERSION="${PROJECT_VERSION}"
    MESHPRO_BINARY="$<TARGET_FILE:meshpro>")
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

meshpro_test(approx_tests
  SOURCES approx/common/progress_errors_test.cpp
          approx/analysis/analysis_test.cpp
          approx/analysis/winding_number_test.cpp
          approx/filters/smooth_sharpen_bilateral_test.cpp
          approx/io/mesh_io_test.cpp
          approx/mesh/mesh_editing_test.cpp
          approx/mesh/mesh_test.cpp
          approx/mesh/overlapping_boxes_test.cpp
          approx/remeshing/edge_split_collapse_test.cpp
          approx/remeshing/face_split_star_test.cpp
          approx/remeshing/quadric_simplification_test.cpp
          approx/remeshing/truncate_bevel_test.cpp
          approx/remeshing/vertex_cluster_test.cpp
          approx/subdivision/loop_catmull_clark_test.cpp
          approx/surfaces/bezier_bspline_test.cpp
          approx/surfaces/revolution_sweep_test.cpp
          approx/warps/noise_inflate_twist_test.cpp
          approx/warps/translate_scale_rotate_test.cpp
  LIBS meshpro_approx)
# Agreement with reference implementations (CGAL, OpenMesh), linked only here and in benchmarks/.
find_package(OpenMesh CONFIG REQUIRED)
meshpro_test(reference_tests
  SOURCES approx/mesh/mesh_editing_reference_test.cpp approx/subdivision/loop_catmull_clark_reference_test.cpp
  LIBS meshpro_approx CGAL::CGAL OpenMeshCore OpenMeshTools)
meshpro_test(exact_tests
  SOURCES exact/boolean_test.cpp exact/crack_fixing_test.cpp exact/crop_test.cpp exact/exact_mesh_test.cpp exact/hole_filling_test.cpp exact/mesh_arrangement_test.cpp exact/rounding_test.cpp exact/self_intersection_removal_test.cpp exact/self_intersections_test.cpp exact/triangle_contact_test.cpp exact/volume_test.cpp
  LIBS meshpro_exact)
set(voxel_test_sources voxel/level_set_test.cpp voxel/level_set_operations_test.cpp)
if(NOT MESHPRO_SANITIZE)
  # The sanitizer run leaves out every VoxelBoolean test (scripts/test-sanitizers.sh), and this
  # file instantiates CGAL's exact corefinement: compiling it there would only cost CI's time.
  list(APPEND voxel_test_sources voxel/exact_agreement_test.cpp)
endif()
meshpro_test(voxel_tests
  SOURCES ${voxel_test_sources}
  LIBS meshpro_voxel meshpro_exact CGAL::CGAL)
add_dependencies(voxel_tests meshpro)  # the memory test measures meshpro's own peak
meshpro_test(cli_tests
  SOURCES cli/bad_input_test.cpp cli/help_usage_test.cpp cli/large_pipeline_test.cpp cli/malformed_input_test.cpp cli/operations_test.cpp cli/pipeline_test.cpp cli/results_test.cpp cli/stress_cases_test.cpp cli/sweep_test.cpp
  LIBS meshpro_cli)
add_dependencies(cli_tests meshpro meshstress)
if(MESHPRO_BUILD_VIEWER)
  meshpro_test(viewer_tests
    SOURCES viewer/controls_test.cpp viewer/panel_test.cpp
    LIBS meshview_core)
  # The rendering tests need an OpenGL context: they run under Xvfb with Mesa's software
  # renderer (installed by scripts/setup.sh), one X server per test program. Tests that start
  # X servers take turns, as xvfb-run -a can pick the same display number when started together.
  add_executable(viewer_render_tests viewer/render_test.cpp)
  target_compile_options(viewer_render_tests PRIVATE ${MESHPRO_WARNINGS})
  target_include_directories(viewer_render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(viewer_render_tests PRIVATE
    MESHPRO_TEST_DATA="${MESHPRO_TEST_DATA}"
    MESHPRO_BINARY="$<TARGET_FILE:meshpro>"
    MESHVIEW_BINARY="$<TARGET_FILE:meshview>")
  target_link_libraries(viewer_render_tests PRIVATE meshview_core GTest::gtest GTest::gtest_main)
  add_dependencies(viewer_render_tests meshview)
  add_test(NAME viewer_render_tests COMMAND xvfb-run -a -s "-screen 0 1024x1024x24" $<TARGET_FILE:viewer_render_tests>)
  set_tests_properties(viewer_render_tests PROPERTIES LABELS viewer_render_tests RESOURCE_LOCK xvfb)
endif()
if(MESHPRO_BUILD_VIEWER)
  add_test(NAME gallery_quick COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer/gallery_test.sh ${PROJECT_BINARY_DIR})
  # The longest test (about a minute, one process at a time): started first, beside the others.
  set_tests_properties(gallery_quick PROPERTIES LABELS gallery RESOURCE_LOCK xvfb TIMEOUT 600 COST 10000)
endif()
add_test(NAME layout COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layout_test.sh)
set_tests_properties(layout PROPERTIES LABELS layout)
add_test(NAME batch_runner COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/batch_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(batch_runner PROPERTIES LABELS batch)
add_test(NAME install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/install_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install PROPERTIES LABELS install)
add_test(NAME meshstress COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/meshstress_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(meshstress PROPERTIES LABELS meshstress)
