# The operation registry and pipeline shared by meshpro and meshview, and the meshpro program.
add_library(meshpro_cli STATIC
  info_report.cpp
  pipeline.cpp
  registry.cpp
)
target_compile_options(meshpro_cli PRIVATE ${MESHPRO_WARNINGS})
target_link_libraries(meshpro_cli PUBLIC meshpro_approx meshpro_exact meshpro_voxel)

add_executable(meshpro main.cpp)
target_compile_options(meshpro PRIVATE ${MESHPRO_WARNINGS})
target_link_libraries(meshpro PRIVATE meshpro_cli)
set_target_properties(meshpro PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
