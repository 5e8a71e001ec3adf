# OpenVDB level-set operations; converts from our mesh at the edge through an adapter.
add_library(meshpro_voxel STATIC
  level_set.cpp
)
target_compile_options(meshpro_voxel PRIVATE ${MESHPRO_WARNINGS})
target_link_libraries(meshpro_voxel PUBLIC meshpro_approx PRIVATE OpenVDB::openvdb TBB::tbb)
