// Every face of a soup matched by a reversed copy (approx/analysis/reversed_copies.h).
#include "approx/analysis/reversed_copies.h"

#include <algorithm>
#include <map>
#include <unordered_map>
#include <vector>

namespace meshpro {

bool every_face_has_reversed_copy(const PolygonSoup& soup) {
  // Corners welded by position, as the reader welds them.
  std::unordered_map<Vec3, uint32_t, Vec3Hash> id_of;
  std::vector<uint32_t> id(soup.points.size());
  for (size_t v = 0; v < soup.points.size(); ++v)
    id[v] = id_of.emplace(soup.points[v], static_cast<uint32_t>(id_of.size())).first->second;
  // A cycle as its rotation starting at its smallest corner: one key per oriented face.
  auto key_of = [](std::vector<uint32_t> cycle) {
    std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
    return cycle;
  };
  std::map<std::vector<uint32_t>, long> balance;  // copies one way minus copies the other way
  size_t faces = 0;
  for (size_t f = 0; f < soup.num_faces(); ++f) {
    std::vector<uint32_t> cycle;
    for (uint32_t i = soup.face_offsets[f]; i < soup.face_offsets[f + 1]; ++i)
      cycle.push_back(id[soup.face_vertices[i]]);
    std::vector<uint32_t> sorted = cycle;
    std::sort(sorted.begin(), sorted.end());
    if (sorted.size() < 3 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) continue;
    ++faces;
    std::vector<uint32_t> reversed(cycle.rbegin(), cycle.rend());
    std::vector<uint32_t> forward = key_of(cycle), backward = key_of(reversed);
    // Both orientations of a face share one entry: the smaller key, counted +1 for itself.
    if (forward < backward)
      ++balance[forward];
    else
      --balance[backward];
  }
  if (faces == 0) return false;
  return std::all_of(balance.begin(), balance.end(), [](const auto& entry) { return entry.second == 0; });
}

}  // namespace meshpro
