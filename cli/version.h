#pragma once
// The version line of meshpro's programs: the version in CMake's project() and the commit built.
#include <string>

namespace meshpro::cli {

// "meshpro 0.1 (commit 1a2b3c4d5e6f)", or "(unknown commit)" when built outside git.
std::string version_line(const std::string& program);

// Whether an argument asks for the version.
inline bool is_version_flag(const std::string& arg) { return arg == "-version" || arg == "--version"; }

}  // namespace meshpro::cli
