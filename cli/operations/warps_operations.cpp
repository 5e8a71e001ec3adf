// The registry's entries for translating, scaling, rotating and warping the vertices (approx/warps/).
#include "approx/warps/noise_inflate_twist.h"
#include "approx/warps/translate_scale_rotate.h"
#include "cli/operations/families.h"
#include "cli/operations/operation_support.h"

namespace meshpro::cli {

std::vector<Operation> warps_operations() {
  return {
      {"translate",
       {real("dx"), real("dy"), real("dz")},
       "move every vertex by (dx, dy, dz)",
       [](Context& c, const Arguments& a) { translate(c.mesh, vec(a, 0)); }},
      {"scale",
       {real("sx"), real("sy"), real("sz")},
       "scale about the origin by (sx, sy, sz)",
       [](Context& c, const Arguments& a) { scale(c.mesh, vec(a, 0)); }},
      {"rotate",
       {real("angle"), real("px"), real("py"), real("pz"), real("vx", Bound::NonZeroDirection), real("vy"), real("vz")},
       "rotate by angle radians, counter-clockwise about the line through p with direction v",
       [](Context& c, const Arguments& a) { rotate(c.mesh, a[0].number, vec(a, 1), vec(a, 4)); }},
      {"noise",
       {real("factor", Bound::NonNegative)},
       "move each vertex randomly, at most factor x its average edge length (direction uniform; see -seed)",
       [](Context& c, const Arguments& a) { add_noise(c.mesh, a[0].number, c.rng); }},
      {"seed",
       {integer("n", Bound::NonNegative)},
       "seed the random generator for the operations that follow (default 426)",
       [](Context& c, const Arguments& a) { c.rng.seed(static_cast<uint64_t>(a[0].integer)); },
       false,
       Operation::Uses::Nothing},
      {"inflate",
       {real("factor")},
       "move each vertex along its normal by factor x its average edge length (negative deflates)",
       [](Context& c, const Arguments& a) { inflate(c.mesh, a[0].number); }},
      {"fun",
       {},
       "twist: turn each vertex about the vertical axis through the centre, from 0 at the bottom to a quarter "
       "turn at the top",
       [](Context& c, const Arguments&) { twist(c.mesh); }},
  };
}

}  // namespace meshpro::cli
