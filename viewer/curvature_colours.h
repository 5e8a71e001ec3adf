#pragma once
// The diverging colour map of curvature: blue for negative, white for zero, red for positive.
#include <array>
#include <vector>

namespace meshpro::viewer {

using Rgb = std::array<float, 3>;

struct CurvatureColours {
  std::vector<Rgb> colours;  // one per value
  // The values shown fully saturated (the legend's ends): negative_range < 0 < positive_range,
  // or 0 when no value has that sign.
  double negative_range = 0, positive_range = 0;
  double min = 0, max = 0;  // the values' true extremes, for the legend
};

// Each sign saturates at the 90th percentile of its own magnitudes, so a few spikes at creases
// or degenerate corners do not wash the rest out to white, and a torus's weaker positive side is
// as visible as its saddle side; a sphere's constant curvature maps to one red.
CurvatureColours curvature_colours(const std::vector<double>& values);
Rgb diverging_colour(double t);  // t in [-1, 1]

}  // namespace meshpro::viewer
