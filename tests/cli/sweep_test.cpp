// The sweep: every registered operation on every shipped mesh and on generated degenerate
// families, run as a user runs meshpro (its own process, under a time limit). Each run must end
// with exit 0-3 (never a signal or a time-out), an error must be one line, and a run that exits
// 0 must keep the operation's promise, checked with exact predicates on the written file.
// The quick part (every operation, the meshes under 64 KB and every generated family) runs in
// every test run; MESHPRO_LARGE_TESTS=1 (scripts/test-large.sh) takes every shipped mesh.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "approx/mesh/mesh.h"
#include "cli/operation_table.h"
#include "cli/registry.h"
#include "exact/self_intersections.h"
#include "test_support.h"

namespace meshpro::cli {
namespace {

namespace fs = std::filesystem;

constexpr double kTimeLimitSeconds = 30;
constexpr uintmax_t kQuickMeshBytes = 64 * 1024;

struct Outcome {
  bool timed_out = false;
  int signal = 0;  // the signal that ended it, 0 if it exited
  int exit_code = -1;
  std::string err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Outcome run_meshpro(const std::vector<std::string>& args, const std::string& err_path) {
  const pid_t child = ::fork();
  if (child == 0) {
    std::vector<char*> argv{const_cast<char*>("meshpro")};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (!std::freopen("/dev/null", "w", stdout) || !std::freopen(err_path.c_str(), "w", stderr)) ::_exit(126);
    ::execv(MESHPRO_BINARY, argv.data());
    ::_exit(127);
  }
  Outcome o;
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  while (::waitpid(child, &status, WNOHANG) == 0) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > kTimeLimitSeconds) {
      ::kill(child, SIGKILL);
      ::waitpid(child, &status, 0);
      o.timed_out = true;
      return o;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
  if (WIFEXITED(status)) o.exit_code = WEXITSTATUS(status);
  o.err = slurp(err_path);
  return o;
}

// ---- generated degenerate families, written as files the way users meet them ----

using Tri = std::array<Vec3, 3>;

void write_stl(const std::string& path, const std::vector<Tri>& tris) {
  std::ofstream out(path);
  out.precision(17);
  out << "solid sweep\n";
  for (const Tri& t : tris) {
    out << " facet normal 0 0 0\n  outer loop\n";
    for (const Vec3& p : t) out << "   vertex " << p.x << " " << p.y << " " << p.z << "\n";
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid sweep\n";
}

std::vector<Tri> box(Vec3 lo, Vec3 hi) {
  const Vec3 v[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z},
                     {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
  const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  std::vector<Tri> t;
  for (const auto& q : quads) {
    t.push_back({v[q[0]], v[q[1]], v[q[2]]});
    t.push_back({v[q[0]], v[q[2]], v[q[3]]});
  }
  return t;
}

std::vector<Tri> operator+(std::vector<Tri> a, const std::vector<Tri>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<Tri> reversed(std::vector<Tri> tris) {
  for (Tri& t : tris) std::swap(t[1], t[2]);
  return tris;
}

std::vector<Tri> icosphere_soup(int frequency, double radius, Vec3 centre) {
  std::vector<Tri> tris;
  const PolygonSoup s = geodesic_sphere(frequency, radius, centre).to_soup();
  for (size_t f = 0; f < s.num_faces(); ++f) {
    const uint32_t* v = &s.face_vertices[s.face_offsets[f]];
    tris.push_back({s.points[v[0]], s.points[v[1]], s.points[v[2]]});
  }
  return tris;
}

// name -> triangles: each a kind of input that keeps coming from real files.
std::map<std::string, std::vector<Tri>> degenerate_families() {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0}, d{0, 0, 1};
  const std::vector<Tri> tetra = {{a, c, b}, {a, b, d}, {b, c, d}, {c, a, d}};
  const Vec3 e{0.2, 0.2, 0.2}, f{0.5, 0.1, 0.6}, g{0.1, 0.6, 0.3};
  const std::vector<Tri> cube = box({0, 0, 0}, {1, 1, 1});
  std::vector<Tri> open_cube = cube;
  open_cube.pop_back();
  std::vector<Tri> grid;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const Vec3 p{double(i), double(j), 0.1 * i * j}, q{i + 1.0, double(j), 0.1 * (i + 1) * j},
          r{i + 1.0, j + 1.0, 0.1 * (i + 1) * (j + 1)}, s{double(i), j + 1.0, 0.1 * i * (j + 1)};
      grid.push_back({p, q, r});
      grid.push_back({p, r, s});
    }
  std::vector<Tri> holed_sphere = icosphere_soup(3, 1, {0, 0, 0});
  holed_sphere.erase(holed_sphere.begin(), holed_sphere.begin() + 3);
  return {
      {"back_to_back_inside_tetra", tetra + std::vector<Tri>{{e, f, g}, {e, g, f}}},
      {"back_to_back_on_a_face", tetra + std::vector<Tri>{{a, b, c}, {a, c, b}, {b, c, d}, {d, c, b}, {e, f, g}}},
      {"duplicated_faces", cube + cube},
      {"duplicated_component_reversed", cube + reversed(cube)},
      {"zero_area_faces", cube + std::vector<Tri>{Tri{Vec3{0, 0, 0}, Vec3{0.5, 0, 0}, Vec3{1, 0, 0}},
                                                  Tri{Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{1, 1, 1}}}},
      {"open_sheet", grid},
      {"open_cube", open_cube},
      {"crossing_cubes_in_one_file", cube + box({0.5, 0.3, 0.2}, {1.5, 1.3, 1.2})},
      {"nested_same_orientation", cube + box({0.25, 0.25, 0.25}, {0.75, 0.75, 0.75})},
      {"nested_cavity", cube + reversed(box({0.25, 0.25, 0.25}, {0.75, 0.75, 0.75}))},
      {"cubes_touching_along_an_edge", cube + box({1, 1, 0}, {2, 2, 1})},
      {"cubes_touching_at_a_vertex", cube + box({1, 1, 1}, {2, 2, 2})},
      {"cubes_sharing_a_face", cube + box({1, 0, 0}, {2, 1, 1})},
      {"crossing_spheres", icosphere_soup(3, 1, {0, 0, 0}) + icosphere_soup(3, 1, {0.7, 0.1, 0.05})},
      {"sphere_with_a_hole", holed_sphere},
      {"inside_out_cube", reversed(cube)},
  };
}

struct Input {
  std::string name, path;
};

const std::vector<Input>& inputs() {
  static const std::vector<Input> all = [] {
    std::vector<Input> list;
    const bool large = std::getenv("MESHPRO_LARGE_TESTS") != nullptr;
    const fs::path root = meshpro::testing::mesh_path("");
    std::vector<fs::path> files;
    for (const auto& entry : fs::recursive_directory_iterator(root))
      if (entry.is_regular_file() && entry.path().filename() != "MANIFEST.md") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& p : files)
      if (large || fs::file_size(p) <= kQuickMeshBytes) list.push_back({fs::relative(p, root).string(), p.string()});
    const fs::path generated = fs::temp_directory_path() / ("meshpro-sweep-" + std::to_string(::getpid()));
    fs::create_directories(generated);
    for (const auto& [name, tris] : degenerate_families()) {
      const std::string path = (generated / (name + ".stl")).string();
      write_stl(path, tris);
      list.push_back({"generated/" + name, path});
    }
    return list;
  }();
  return all;
}

// ---- the promises, checked on the written file with exact predicates ----

struct Promise {
  bool closed = false, crossing_free = false, no_zero_area = false;
  bool made_faces_cross_nothing = false;  // no crossing pair involves a face the operation made
};

Promise promise_of(const std::string& op, const Mesh& input, bool input_crossing_free) {
  Promise p;
  const bool closed = input.is_closed() && input.num_faces() > 0;
  if (op == "fixholes") p.closed = p.made_faces_cross_nothing = true;
  if (op == "fixintersections") p.crossing_free = true, p.closed = closed;
  if (op == "union" || op == "intersect" || op == "subtract") p.closed = p.crossing_free = true;
  if (op == "cropcap") p.closed = closed, p.crossing_free = input_crossing_free, p.made_faces_cross_nothing = true;
  if (op == "crop") p.crossing_free = input_crossing_free;
  if (op == "voxelremesh" || op == "offset") p.closed = p.crossing_free = p.no_zero_area = true;
  return p;
}

// Closed as written, by the file's own vertex indices (no welding): every directed edge is matched
// by as many uses in the other direction. Returns the number of unmatched uses.
size_t unmatched_edge_uses(const PolygonSoup& soup) {
  std::map<std::pair<uint32_t, uint32_t>, long> uses;
  for (size_t f = 0; f < soup.num_faces(); ++f) {
    const uint32_t* v = &soup.face_vertices[soup.face_offsets[f]];
    const size_t n = soup.face_size(f);
    for (size_t k = 0; k < n; ++k) {
      const uint32_t a = v[k], b = v[(k + 1) % n];
      if (a < b)
        ++uses[{a, b}];
      else
        --uses[{b, a}];
    }
  }
  size_t unmatched = 0;
  for (const auto& [edge, balance] : uses) unmatched += static_cast<size_t>(std::labs(balance));
  return unmatched;
}

// A face by its corners' positions, in sorted order: the same key wherever the face is numbered.
std::vector<std::array<double, 3>> corner_key(const Mesh& m, Index f) {
  std::vector<std::array<double, 3>> key;
  m.for_each_face_halfedge(f, [&](Index h) {
    const Vec3& p = m.position(m.to_vertex(h));
    key.push_back({p.x + 0.0, p.y + 0.0, p.z + 0.0});  // + 0.0: -0 and 0 alike
  });
  std::sort(key.begin(), key.end());
  return key;
}

// The crossing pairs of `out` with a face that `in` does not have (a face the operation made),
// counted exactly: what the input's own crossings cannot explain.
size_t crossings_of_made_faces(const Mesh& in, const Mesh& out) {
  std::set<std::vector<std::array<double, 3>>> input_faces;
  for (Index f = 0; f < in.num_faces(); ++f) input_faces.insert(corner_key(in, f));
  std::vector<Index> made;
  for (Index f = 0; f < out.num_faces(); ++f)
    if (!input_faces.count(corner_key(out, f))) made.push_back(f);
  return exact::self_intersecting_face_pairs(out, made).size();
}

std::string broken_promise(const Promise& p, const PolygonSoup& soup, const Mesh& in, const Mesh& out) {
  if (p.closed) {
    if (const size_t open = unmatched_edge_uses(soup))
      return "not closed: " + std::to_string(open) + " unmatched edge uses";
    // Closed as written must also read back closed: welding coincident copies (what splitting a
    // non-manifold edge leaves) and splitting the edges that makes would open it again.
    if (!out.is_closed()) return "closed as written, but open as meshpro reads it back";
  }
  if (p.crossing_free) {
    const size_t crossings = exact::count_self_intersections(out);
    if (crossings) return std::to_string(crossings) + " crossing face pairs";
  }
  if (p.made_faces_cross_nothing && !p.crossing_free)
    if (const size_t crossings = crossings_of_made_faces(in, out))
      return std::to_string(crossings) + " crossing face pairs with a face the operation made";
  if (p.no_zero_area) {
    const size_t flat = exact::count_zero_area_faces(out);
    if (flat) return std::to_string(flat) + " zero-area faces";
  }
  return "";
}

class Sweep : public ::testing::TestWithParam<std::string> {};

TEST_P(Sweep, EveryInputEndsInAResultThatKeepsThePromiseOrInAOneLineError) {
  const std::string op = GetParam();
  const auto row = table().find(op);
  ASSERT_NE(row, table().end()) << "-" << op << " has no row in operation_table.h";
  const fs::path scratch = fs::temp_directory_path() / ("meshpro-sweep-" + std::to_string(::getpid()) + "-" + op);
  fs::create_directories(scratch);
  const std::string out_path = (scratch / "out.off").string(), err_path = (scratch / "err.txt").string();
  size_t succeeded = 0, refused = 0;
  for (const Input& in : inputs()) {
    SCOPED_TRACE("meshpro " + in.path + " out.off -" + op);
    fs::remove(out_path);
    std::vector<std::string> args = {in.path, out_path};
    // The voxel path at a coarser grid than its default: the same code, a tenth of the time.
    if (op == "offset" || op == "voxelremesh") args.insert(args.end(), {"-voxelsize", "0.03"});
    args.push_back("-" + op);
    args.insert(args.end(), row->second.args.begin(), row->second.args.end());
    const Outcome o = run_meshpro(args, err_path);
    ASSERT_FALSE(o.timed_out) << "no answer within " << kTimeLimitSeconds << " s";
    ASSERT_EQ(o.signal, 0) << "killed by signal " << o.signal << ": " << o.err;
    ASSERT_GE(o.exit_code, 0);
    ASSERT_LE(o.exit_code, 3) << o.err;
    if (o.exit_code != 0) {
      ++refused;
      EXPECT_NE(o.exit_code, 1) << "a usage error for valid parameters: " << o.err;
      // Warnings that came before (what a reader left out of the file) are lines of their own.
      std::string error = o.err;
      while (error.rfind("meshpro: warning: ", 0) == 0 && error.find('\n') != std::string::npos)
        error.erase(0, error.find('\n') + 1);
      EXPECT_EQ(error.rfind("meshpro: error: ", 0), 0u) << o.err;
      EXPECT_EQ(std::count(error.begin(), error.end(), '\n'), 1) << "not one line: " << o.err;
      EXPECT_FALSE(fs::exists(out_path)) << "an output was left behind by a failed run";
      continue;
    }
    ++succeeded;
    Mesh input, output;
    PolygonSoup written;
    try {
      input = read_mesh(in.path);
      written = read_soup(out_path);
      output = Mesh::from_soup(written);
    } catch (const Error& e) {
      ADD_FAILURE() << "the output does not read back: " << e.what();
      continue;
    }
    // An exact operation that empties a mesh says why, in one warning line.
    const bool exact_op =
        find_operation(op)->uses == Operation::Uses::Exact || op == "fixintersections" || op == "fixholes";
    if (exact_op && input.num_faces() > 0 && output.num_faces() == 0) {
      EXPECT_NE(o.err.find("meshpro: warning: -" + op + ": the result is empty: "), std::string::npos)
          << "a non-empty input became an empty result without a word: " << o.err;
    }
    const Promise promise = promise_of(op, input, exact::count_self_intersections(input) == 0);
    const std::string broken = broken_promise(promise, written, input, output);
    EXPECT_TRUE(broken.empty()) << "exit 0, but the result is " << broken;
  }
  std::cout << "-" << op << ": " << succeeded << " results, " << refused << " refusals over " << inputs().size()
            << " inputs\n";
  fs::remove_all(scratch);
}

std::vector<std::string> operation_names() {
  std::vector<std::string> names;
  for (const Operation& op : operations()) names.push_back(op.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(AllOperations, Sweep, ::testing::ValuesIn(operation_names()),
                         [](const ::testing::TestParamInfo<std::string>& param) { return param.param; });

}  // namespace
}  // namespace meshpro::cli
