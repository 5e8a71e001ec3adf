// The registry's entries for subdivision surfaces (approx/subdivision/).
#include "approx/subdivision/loop_catmull_clark.h"
#include "cli/operations/families.h"
#include "cli/operations/operation_support.h"

namespace meshpro::cli {

std::vector<Operation> subdivision_operations() {
  return {
      {"loop",
       {},
       "Loop subdivision (triangle meshes; boundary rules for open meshes)",
       [](Context& c, const Arguments&) { loop_subdivision(c.mesh); }},
      {"catmullclark",
       {},
       "Catmull-Clark subdivision of any polygon mesh (boundary rules for open meshes)",
       [](Context& c, const Arguments&) { catmull_clark_subdivision(c.mesh); }},
  };
}

}  // namespace meshpro::cli
