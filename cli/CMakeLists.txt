# The operation registry and pipeline shared by meshpro and meshview, the meshpro program, and meshstress.
# Process plumbing of the programs (meshpro, meshview, the benchmarks): how they allocate memory.
add_library(meshpro_process STATIC memory_policy.cpp)
target_include_directories(meshpro_process PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(meshpro_process PRIVATE ${MESHPRO_WARNINGS})

# The version header, written at every build so that it names the commit built.
set(MESHPRO_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/meshpro_version.h)
add_custom_target(meshpro_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${MESHPRO_VERSION_HEADER}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${MESHPRO_VERSION_HEADER}
  COMMENT "meshpro version header")

add_library(meshpro_cli STATIC
  info_report.cpp
  operations/analysis_operations.cpp
  operations/boolean_crop_operations.cpp
  operations/filters_operations.cpp
  operations/operation_support.cpp
  operations/remeshing_operations.cpp
  operations/repair_operations.cpp
  operations/subdivision_operations.cpp
  operations/surfaces_operations.cpp
  operations/voxel_operations.cpp
  operations/warps_operations.cpp
  pipeline.cpp
  registry.cpp
  stress_cases.cpp
  version.cpp
)
add_dependencies(meshpro_cli meshpro_version_header)
target_include_directories(meshpro_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_options(meshpro_cli PRIVATE ${MESHPRO_WARNINGS})
target_link_libraries(meshpro_cli PUBLIC meshpro_approx meshpro_exact meshpro_voxel)

add_executable(meshpro main.cpp)
target_compile_options(meshpro PRIVATE ${MESHPRO_WARNINGS})
target_link_libraries(meshpro PRIVATE meshpro_cli meshpro_process)
set_target_properties(meshpro PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# meshstress: seeded near-coplanar boolean cases through the exact and voxel paths, checked exactly.
add_executable(meshstress meshstress.cpp)
target_compile_options(meshstress PRIVATE ${MESHPRO_WARNINGS})
target_compile_definitions(meshstress PRIVATE MESHPRO_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
target_link_libraries(meshstress PRIVATE meshpro_cli)
set_target_properties(meshstress PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# meshpro's man page, written by meshpro itself from the registry (-help man), so it cannot drift.
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/man/meshpro.1
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/man
  COMMAND meshpro -help man > ${PROJECT_BINARY_DIR}/man/meshpro.1
  DEPENDS meshpro
  COMMENT "meshpro man page")
add_custom_target(meshpro_man ALL DEPENDS ${PROJECT_BINARY_DIR}/man/meshpro.1)
# And its bash completion, the same way, installed where Debian's bash-completion looks.
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/completion/meshpro
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/completion
  COMMAND meshpro -help bash > ${PROJECT_BINARY_DIR}/completion/meshpro
  DEPENDS meshpro
  COMMENT "meshpro bash completion")
add_custom_target(meshpro_completion ALL DEPENDS ${PROJECT_BINARY_DIR}/completion/meshpro)

install(TARGETS meshpro meshstress RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_BINARY_DIR}/man/meshpro.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${PROJECT_BINARY_DIR}/completion/meshpro DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
