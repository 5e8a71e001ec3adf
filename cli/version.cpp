#include "cli/version.h"

#include "meshpro_version.h"  // generated in the build tree

namespace meshpro::cli {

std::string version_line(const std::string& program) {
  return program + " " + MESHPRO_VERSION + " (" + MESHPRO_COMMIT + ")";
}

}  // namespace meshpro::cli
