#include "viewer/curvature_colours.h"

#include <algorithm>
#include <cmath>

namespace meshpro::viewer {

Rgb diverging_colour(double t) {
  t = std::clamp(t, -1.0, 1.0);
  const Rgb white{0.95f, 0.95f, 0.95f}, red{0.80f, 0.10f, 0.10f}, blue{0.12f, 0.25f, 0.85f};
  const Rgb& end = t < 0 ? blue : red;
  const float s = static_cast<float>(std::abs(t));
  return {white[0] + s * (end[0] - white[0]), white[1] + s * (end[1] - white[1]), white[2] + s * (end[2] - white[2])};
}

namespace {
// The 90th percentile of the magnitudes of the values with this sign; 0 when there are none.
double percentile_of_sign(const std::vector<double>& values, double sign) {
  std::vector<double> magnitudes;
  for (const double v : values)
    if (std::isfinite(v) && v * sign > 0) magnitudes.push_back(std::abs(v));
  if (magnitudes.empty()) return 0;
  const auto at = magnitudes.begin() + static_cast<long>(0.9 * (magnitudes.size() - 1));
  std::nth_element(magnitudes.begin(), at, magnitudes.end());
  return *at;
}
}  // namespace

CurvatureColours curvature_colours(const std::vector<double>& values) {
  CurvatureColours result;
  result.negative_range = -percentile_of_sign(values, -1);
  result.positive_range = percentile_of_sign(values, 1);
  bool first = true;
  for (const double v : values)
    if (std::isfinite(v)) {
      result.min = first ? v : std::min(result.min, v);
      result.max = first ? v : std::max(result.max, v);
      first = false;
    }
  result.colours.reserve(values.size());
  for (const double v : values) {
    double t = 0;
    if (std::isfinite(v) && v < 0 && result.negative_range < 0) t = -v / result.negative_range;
    if (std::isfinite(v) && v > 0 && result.positive_range > 0) t = v / result.positive_range;
    result.colours.push_back(diverging_colour(t));
  }
  return result;
}

}  // namespace meshpro::viewer
