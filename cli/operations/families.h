#pragma once
// The families of operations, each declared as one table in its own file of cli/operations/; the
// registry (cli/registry.cpp) lists them in this order, which is the order of -help.
#include <vector>

#include "cli/registry.h"

namespace meshpro::cli {

std::vector<Operation> warps_operations();
std::vector<Operation> filters_operations();
std::vector<Operation> remeshing_operations();
std::vector<Operation> subdivision_operations();
std::vector<Operation> surfaces_operations();
std::vector<Operation> analysis_operations();
std::vector<Operation> repair_operations();
std::vector<Operation> boolean_crop_operations();
std::vector<Operation> voxel_operations();

}  // namespace meshpro::cli
