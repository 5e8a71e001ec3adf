# OpenVDB level-set operations; converts from our mesh at the edge through an adapter.
add_library(meshpro_voxel STATIC
  level_set.cpp
  level_set_operations.cpp
)
target_compile_options(meshpro_voxel PRIVATE ${MESHPRO_WARNINGS})
target_link_libraries(meshpro_voxel PUBLIC meshpro_approx PRIVATE OpenVDB::openvdb TBB::tbb)
if(MESHPRO_FUZZ)
  # As exact/: linked by the registry the argument fuzzer parses with, never run there.
  target_compile_options(meshpro_voxel PRIVATE -fno-sanitize=all -g0 -O0)
endif()
