# The operation registry and pipeline shared by meshpro and meshview, the meshpro program, and meshstress.
add_library(meshpro_cli STATIC
  info_report.cpp
  pipeline.cpp
  registry.cpp
  stress_cases.cpp
)
target_compile_options(meshpro_cli PRIVATE ${MESHPRO_WARNINGS})
target_link_libraries(meshpro_cli PUBLIC meshpro_approx meshpro_exact meshpro_voxel)

add_executable(meshpro main.cpp)
target_compile_options(meshpro PRIVATE ${MESHPRO_WARNINGS})
target_link_libraries(meshpro PRIVATE meshpro_cli)
set_target_properties(meshpro PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# meshstress: seeded near-coplanar boolean cases through the exact and voxel paths, checked exactly.
add_executable(meshstress meshstress.cpp)
target_compile_options(meshstress PRIVATE ${MESHPRO_WARNINGS})
target_compile_definitions(meshstress PRIVATE MESHPRO_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
target_link_libraries(meshstress PRIVATE meshpro_cli)
set_target_properties(meshstress PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
