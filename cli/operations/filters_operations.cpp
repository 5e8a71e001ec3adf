// The registry's entries for the smoothing filters (approx/filters/).
#include "approx/filters/smooth_sharpen_bilateral.h"
#include "cli/operations/families.h"
#include "cli/operations/operation_support.h"

namespace meshpro::cli {

std::vector<Operation> filters_operations() {
  return {
      {"smooth",
       {},
       "Gaussian-weighted average of each vertex and its neighbours, sigma = its average edge length",
       [](Context& c, const Arguments&) { smooth(c.mesh); }},
      {"sharpen",
       {},
       "move each vertex by exactly the opposite of the -smooth displacement",
       [](Context& c, const Arguments&) { sharpen(c.mesh); }},
      {"smoothbilateral",
       {},
       "feature-preserving bilateral smoothing (Jones, Durand, Desbrun 2003): vertices move onto nearby face planes",
       [](Context& c, const Arguments&) { smooth_bilateral(c.mesh); }},
  };
}

}  // namespace meshpro::cli
