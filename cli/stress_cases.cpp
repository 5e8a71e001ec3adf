#include "cli/stress_cases.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>

#include "approx/io/mesh_io.h"
#include "approx/mesh/bounding_box.h"
#include "approx/surfaces/primitive_shapes.h"
#include "approx/warps/translate_scale_rotate.h"
#include "exact/self_intersections.h"

namespace meshpro::cli {

namespace {
Mesh unit_cube() { return box_grid(1); }  // [0, 1]^3

Mesh moved(Mesh mesh, const Vec3& offset) {
  translate(mesh, offset);
  return mesh;
}

Mesh box(const Vec3& lo, const Vec3& hi) {
  Mesh m = box_grid(1, hi - lo);
  translate(m, lo);
  return m;
}

std::string exponent_name(int k) { return "1e-" + std::to_string(k); }

void add_named_cases(std::vector<StressCase>& cases) {
  const Mesh cube = unit_cube();
  const Vec3 centre{0.5, 0.5, 0.5};
  const struct {
    const char* name;
    Vec3 axis;
  } axes[] = {{"x", {1, 0, 0}}, {"y", {0, 1, 0}}, {"z", {0, 0, 1}}, {"generic", {0.36, 0.48, 0.8}}};
  for (const auto& axis : axes)
    for (int k = 3; k <= 15; ++k) {
      Mesh b = cube;
      rotate(b, std::pow(10.0, -k), centre, axis.axis);
      cases.push_back({std::string("cube rotated about ") + axis.name,
                       "rotate_" + std::string(axis.name) + "_" + exponent_name(k), cube, b});
    }
  for (const int ulps : {1, 2, 10}) {
    Mesh b = cube;
    for (Vec3& p : b.positions_for_update())
      for (int i = 0; i < 3; ++i)
        for (int u = 0; u < ulps; ++u) p[i] = std::nextafter(p[i], 2.0);
    cases.push_back({"cube translated by ulps", "ulps_" + std::to_string(ulps), cube, b});
  }
  cases.push_back({"sharing a face, an edge, a vertex", "share_face", cube, moved(cube, {1, 0, 0})});
  cases.push_back({"sharing a face, an edge, a vertex", "share_edge", cube, moved(cube, {1, 1, 0})});
  cases.push_back({"sharing a face, an edge, a vertex", "share_vertex", cube, moved(cube, {1, 1, 1})});
  cases.push_back({"thin slab crossing a box", "slab_1e-10", cube, box({-0.5, -0.5, 0.5}, {1.5, 1.5, 0.5 + 1e-10})});
  cases.push_back({"coplanar overlapping faces", "coplanar_half_offset", cube, moved(cube, {0.5, 0.5, 0})});
  cases.push_back({"coplanar overlapping faces", "coplanar_inset", cube, box({0.25, 0.25, 0}, {0.75, 0.75, 1})});
  // 320 faces: every face of the copy meets its twin, so the cut grows with the square of the faces.
  const Mesh sphere = geodesic_sphere(4);
  for (const int k : {3, 6, 9, 12}) {
    Mesh b = sphere;
    rotate(b, std::pow(10.0, -k), {0, 0, 0}, {0.36, 0.48, 0.8});
    cases.push_back({"sphere and a copy rotated about its centre", "sphere_rotated_" + exponent_name(k), sphere, b});
  }
  cases.push_back({"nested and touching from inside", "nested", cube, box({0.25, 0.25, 0.25}, {0.75, 0.75, 0.75})});
  cases.push_back(
      {"nested and touching from inside", "touching_inside_face", cube, box({0, 0.25, 0.25}, {0.5, 0.75, 0.75})});
  cases.push_back({"nested and touching from inside", "touching_inside_corner", cube, box({0, 0, 0}, {0.5, 0.5, 0.5})});
}

// An axis-aligned box with integer corners.
struct GridBox {
  std::array<int, 3> lo, hi;
  bool holds(const std::array<int, 3>& cell_lo) const {  // the unit-or-larger cell starting there
    for (int k = 0; k < 3; ++k)
      if (cell_lo[k] < lo[k] || cell_lo[k] >= hi[k]) return false;
    return true;
  }
};

// The boxes as one mesh, each box with its own corners (coincident corners of two boxes stay
// apart, so that no face of one is merged with a face of another).
Mesh boxes_mesh(const std::vector<GridBox>& boxes) {
  PolygonSoup soup;
  for (const GridBox& b : boxes) {
    const Mesh m =
        box({double(b.lo[0]), double(b.lo[1]), double(b.lo[2])}, {double(b.hi[0]), double(b.hi[1]), double(b.hi[2])});
    soup.append(m.to_soup());
  }
  return *Mesh::from_closed_manifold_soup(soup);
}

// The volumes of the union of each operand's boxes and of the four booleans, by coordinate
// compression: the boxes' corner coordinates cut space into cells, each inside a box or not.
ExpectedVolumes box_volumes(const std::vector<GridBox>& a, const std::vector<GridBox>& b) {
  std::array<std::vector<int>, 3> cuts;
  for (const auto* boxes : {&a, &b})
    for (const GridBox& box : *boxes)
      for (int k = 0; k < 3; ++k) cuts[k].push_back(box.lo[k]), cuts[k].push_back(box.hi[k]);
  for (auto& c : cuts) {
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
  }
  auto inside = [](const std::vector<GridBox>& boxes, const std::array<int, 3>& cell) {
    return std::any_of(boxes.begin(), boxes.end(), [&](const GridBox& box) { return box.holds(cell); });
  };
  int64_t va = 0, vb = 0, vu = 0, vi = 0, vab = 0, vba = 0;  // integers: the volumes are exact
  for (size_t i = 0; i + 1 < cuts[0].size(); ++i)
    for (size_t j = 0; j + 1 < cuts[1].size(); ++j)
      for (size_t k = 0; k + 1 < cuts[2].size(); ++k) {
        const std::array<int, 3> cell = {cuts[0][i], cuts[1][j], cuts[2][k]};
        const int64_t volume =
            int64_t(cuts[0][i + 1] - cuts[0][i]) * (cuts[1][j + 1] - cuts[1][j]) * (cuts[2][k + 1] - cuts[2][k]);
        const bool in_a = inside(a, cell), in_b = inside(b, cell);
        va += in_a * volume, vb += in_b * volume, vu += (in_a || in_b) * volume, vi += (in_a && in_b) * volume;
        vab += (in_a && !in_b) * volume, vba += (in_b && !in_a) * volume;
      }
  ExpectedVolumes e;
  e.a = double(va), e.b = double(vb), e.union_ab = double(vu), e.intersection = double(vi);
  e.a_minus_b = double(vab), e.b_minus_a = double(vba);
  return e;
}

// Seeded boxes cases: 2 to 20 boxes an operand on a grid of 4 to 8 cells a side; one case in
// `rotate_every` turned (both operands, about the grid's centre) by one generic rotation.
void add_box_cases(std::vector<StressCase>& cases, size_t count, uint64_t seed, size_t rotate_every) {
  std::mt19937_64 rng(seed ^ 0xB0BE5ull);
  std::uniform_int_distribution<int> box_count(2, 20), grid(4, 8);
  std::uniform_real_distribution<double> angle(0.2, 3.0);
  std::normal_distribution<double> normal;
  for (size_t n = 0; n < count; ++n) {
    const int g = grid(rng);
    auto random_boxes = [&] {
      std::vector<GridBox> boxes(box_count(rng));
      for (GridBox& box : boxes)
        for (int k = 0; k < 3; ++k) {
          box.lo[k] = std::uniform_int_distribution<int>(0, g - 1)(rng);
          box.hi[k] = std::uniform_int_distribution<int>(box.lo[k] + 1, g)(rng);
        }
      return boxes;
    };
    const std::vector<GridBox> a = random_boxes(), b = random_boxes();
    StressCase c{kBoxesFamily, "boxes_" + std::to_string(n), boxes_mesh(a), boxes_mesh(b), box_volumes(a, b)};
    c.expected->relative_tolerance = 1e-12;
    if (n % rotate_every == rotate_every - 1) {
      const Vec3 axis = normalized(Vec3{normal(rng), normal(rng), normal(rng)});
      const double turn = angle(rng), half = 0.5 * g;
      rotate(c.a, turn, {half, half, half}, axis);
      rotate(c.b, turn, {half, half, half}, axis);
      c.family = kRotatedBoxesFamily;
      c.name += "_rotated";
      c.expected->relative_tolerance = 1e-9;
    }
    c.name += "_" + std::to_string(a.size()) + "x" + std::to_string(b.size());
    cases.push_back(std::move(c));
  }
}

// The shipped boolean pairs the exact path takes, as (A, B) file pairs.
std::vector<std::pair<std::string, std::string>> shipped_pairs(const std::string& root) {
  const std::string b = root + "/real/booleans/";
  const std::string coplanar = b + "cgal_coplanar_cube/";
  std::vector<std::pair<std::string, std::string>> pairs = {
      {coplanar + "cube.off", coplanar + "coplanar_with_cube.off"},
      {coplanar + "cube.off", coplanar + "coplanar_with_cube2.off"},
      {coplanar + "cube.off", coplanar + "cube_on_cube_edge.off"},
      {coplanar + "cube.off", coplanar + "cube_on_cube_corner.off"},
      {b + "mcut_052/src-mesh052.off", b + "mcut_052/cut-mesh052.off"},
      {b + "mcut_057/src-mesh057.off", b + "mcut_057/cut-mesh057.off"},
      {b + "mcut_042/src-mesh042.off", b + "mcut_042/cut-mesh042.off"},
      {b + "manifold_offset34/Offset3.obj", b + "manifold_offset34/Offset4.obj"},
      {b + "ballA_ballB/ballA.off", b + "ballA_ballB/ballB.off"},
  };
  std::vector<std::pair<std::string, std::string>> present;
  for (const auto& pair : pairs)
    if (std::filesystem::exists(pair.first) && std::filesystem::exists(pair.second)) present.push_back(pair);
  return present;
}

std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }
}  // namespace

std::vector<StressCase> stress_cases(size_t count, uint64_t seed, const std::string& shipped_meshes, bool only_boxes) {
  std::vector<StressCase> cases;
  if (only_boxes) {
    add_box_cases(cases, count, seed, 2);
    return cases;
  }
  add_named_cases(cases);
  if (cases.size() < count) add_box_cases(cases, std::min(kDefaultBoxCases, count - cases.size()), seed, 10);
  if (cases.size() >= count) {
    cases.resize(count);
    return cases;
  }
  const auto pairs = shipped_pairs(shipped_meshes);
  if (pairs.empty()) return cases;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<size_t> pick(0, pairs.size() - 1);
  std::uniform_int_distribution<int> exponent(3, 15);
  std::normal_distribution<double> normal;
  std::map<std::string, Mesh> loaded;
  auto load = [&](const std::string& path) -> const Mesh& {
    auto it = loaded.find(path);
    if (it == loaded.end()) it = loaded.emplace(path, read_mesh(path)).first;
    return it->second;
  };
  for (size_t n = 0; cases.size() < count; ++n) {
    const auto& [path_a, path_b] = pairs[pick(rng)];
    const Mesh& a = load(path_a);
    Mesh b = load(path_b);
    const BoundingBox box = bounding_box(b);
    const int angle_exponent = exponent(rng), offset_exponent = exponent(rng);
    const Vec3 axis = normalized(Vec3{normal(rng), normal(rng), normal(rng)});
    const Vec3 direction = normalized(Vec3{normal(rng), normal(rng), normal(rng)});
    rotate(b, std::pow(10.0, -angle_exponent), box.center(), axis);
    translate(b, direction * (std::pow(10.0, -offset_exponent) * box.radius()));
    cases.push_back({"tiny rigid motions of shipped pairs",
                     "motion_" + std::to_string(n) + "_" + stem(path_a) + "_" + stem(path_b) + "_rot" +
                         exponent_name(angle_exponent) + "_off" + exponent_name(offset_exponent),
                     a, std::move(b)});
  }
  return cases;
}

std::string solid_defect(const PolygonSoup& soup) {
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (size_t f = 0; f < soup.num_faces(); ++f) {
    const uint32_t* v = &soup.face_vertices[soup.face_offsets[f]];
    const size_t n = soup.face_size(f);
    for (size_t k = 0; k < n; ++k) ++directed[{v[k], v[(k + 1) % n]}];
  }
  size_t repeated = 0, unmatched = 0;
  for (const auto& [edge, uses] : directed) {
    repeated += uses > 1;
    const auto reverse = directed.find({edge.second, edge.first});
    unmatched += reverse == directed.end() || reverse->second != uses;
  }
  if (repeated)
    return std::to_string(repeated) + " directed edges used more than once (not oriented, or not edge-manifold)";
  if (unmatched) return std::to_string(unmatched) + " edges without their reverse (not closed)";
  const Mesh mesh = Mesh::from_soup(soup, nullptr, /*points_distinct=*/true);
  return exact::zero_area_or_crossing_defect(mesh);
}

}  // namespace meshpro::cli
