// Turns the benchmarks' CSV rows into the Markdown of RESULTS.md: one table per family of
// operations (file formats, double-precision operations, exact operations, voxel operations), a
// row per peer of each case with its time, the ratio peer / meshpro (above 1: meshpro is faster),
// peak memory and output size; then the scaling exponent of every operation between the two
// largest spheres, and the quality of simplification.
//   bench_report results.csv [notes.txt] [--plots DIR]
// Plots are linked when DIR (the folder RESULTS.md's plots/ links point into) holds them.
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Row {
  std::string operation, input, tool, status, notes;
  size_t input_faces = 0, output_faces = 0;
  double seconds = 0, peak_mb = 0;
  double quality = -1;
  size_t input_bytes = 0, page_faults = 0;
  double operation_mb = 0, double_meshes_mb = 0;  // what the operation held, against its double meshes
  double rounding_share = -1;                     // an exact operation's rounding, over its time
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string field;
  while (std::getline(s, field, ',')) out.push_back(field);
  return out;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

struct Family {
  const char* title;
  const char* slug;  // the plots' file names
  const char* about;
};
const Family kFamilies[] = {
    {"File formats", "file-formats",
     "Reading a file into a mesh with its halfedges (the reader's repairs included), writing one (17 significant "
     "digits in text), and building the halfedges from a soup already in memory. `file scan (the limit)` reads the "
     "file and touches every byte, counting lines: no reader can be faster on one core; its ratio says what share "
     "of meshpro's time that floor is. The notes give each reader's bytes per second and its minor page faults "
     "per run (the process's, its set-up included): with the file in the page cache, parsing and the faults of "
     "fresh memory are what a reader's time is made of."},
    {"Double-precision operations", "double",
     "Subdivision, smoothing and the other operations on doubles. Most have no peer that does the same thing; "
     "their rows give meshpro's speed and scaling alone."},
    {"Exact operations", "exact",
     "meshpro's figures are from doubles to doubles: the exact meshes made, the operands checked (closed in the "
     "winding sense), the operation, and the checked rounding. `CGAL exact kernel` is CGAL's corefinement alone on "
     "exact meshes made beforehand; `CGAL exact kernel checked` adds the checks meshpro makes. Manifold (npm's "
     "manifold-3d, WASM) is timed in two parts, building the manifolds and the boolean. Blender's exact solver "
     "(3.4, headless) is timed on applying the modifier; its output, as Blender stores it (float32 coordinates, "
     "polygons), is checked by meshpro's exact checks (notes). Manifold also works on float32 coordinates. The "
     "notes of meshpro's booleans, crops and hole fills say what the operation held at its peak (what its process "
     "grew by, its program's code aside, plus the inputs the pipeline keeps meanwhile) against the double meshes of "
     "its inputs and output."},
    {"Voxel operations", "voxel",
     "The voxel union: both meshes to narrow-band level sets, their union, the isosurface back to a mesh."},
};

size_t family_of(const std::string& operation) {
  auto starts = [&](const char* prefix) { return operation.rfind(prefix, 0) == 0; };
  if (starts("read ") || starts("write ") || starts("build from soup") || starts("whole process")) return 0;
  if (operation.find("(voxel") != std::string::npos) return 3;
  if (starts("union") || starts("intersection") || starts("difference") || starts("crop") || starts("stitch") ||
      starts("fill a ") || starts("count crossing") || starts("fix intersections"))
    return 2;
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: bench_report results.csv [notes.txt] [--plots DIR]\n";
    return 1;
  }
  std::ifstream in(argv[1]);
  std::vector<Row> rows;
  std::string line;
  while (std::getline(in, line)) {
    const auto f = split(line);
    if (f.size() < 9 || f[0] == "operation") continue;
    Row r;
    r.operation = f[0], r.input = f[1], r.input_faces = std::stoull(f[2]), r.tool = f[3];
    r.seconds = std::stod(f[4]), r.peak_mb = std::stod(f[5]), r.output_faces = std::stoull(f[6]), r.status = f[8];
    if (f.size() > 9 && !f[9].empty()) r.quality = std::stod(f[9]);
    if (f.size() > 10) r.notes = f[10];
    if (f.size() > 11 && !f[11].empty()) r.input_bytes = std::stoull(f[11]);
    if (f.size() > 12 && !f[12].empty()) r.page_faults = std::stoull(f[12]);
    if (f.size() > 14 && !f[13].empty() && !f[14].empty())
      r.operation_mb = std::stod(f[13]), r.double_meshes_mb = std::stod(f[14]);
    if (f.size() > 15 && !f[15].empty()) r.rounding_share = std::stod(f[15]);
    rows.push_back(r);
  }
  std::vector<std::string> notes;
  std::string plots;
  for (int i = 2; i < argc; ++i) {
    if (std::strcmp(argv[i], "--plots") == 0 && i + 1 < argc) {
      plots = argv[++i];
      continue;
    }
    std::ifstream note_file(argv[i]);
    while (std::getline(note_file, line))
      if (!line.empty()) notes.push_back(line);
  }

  // Cases keyed by (operation, input) in first-seen order, each with its tools in first-seen order.
  std::vector<std::pair<std::string, std::string>> keys;
  std::map<std::pair<std::string, std::string>, std::vector<const Row*>> cases;
  for (const Row& r : rows) {
    const auto key = std::make_pair(r.operation, r.input);
    if (!cases.count(key)) keys.push_back(key);
    cases[key].push_back(&r);
  }
  auto seconds = [](const Row* r) { return r->status != "ok" ? r->status : fmt("%.4f", r->seconds); };

  // The plots this run drew, by family: time against faces, and the ratios.
  auto exists = [&](const std::string& name) {
    struct stat st;
    return !plots.empty() && ::stat((plots + "/" + name).c_str(), &st) == 0;
  };
  std::string time_links, ratio_links;
  for (const Family& f : kFamilies) {
    const std::string time = std::string("time-") + f.slug + ".png", ratio = std::string("ratio-") + f.slug + ".png";
    if (exists(time))
      time_links += std::string(time_links.empty() ? "" : ", ") + "[" + f.title + "](plots/" + time + ")";
    if (exists(ratio))
      ratio_links += std::string(ratio_links.empty() ? "" : ", ") + "[" + f.title + "](plots/" + ratio + ")";
  }
  if (time_links.empty() && ratio_links.empty()) {
    std::cout << "Plots: none in this run (they need python3-matplotlib, and two sizes of sphere for the times).\n\n";
  } else {
    if (!time_links.empty())
      std::cout << "Time against faces on the generated spheres, log-log, every tool: " << time_links << ".\n";
    if (!ratio_links.empty())
      std::cout << "Peer / meshpro on the largest generated sphere of each case: " << ratio_links << ".\n";
    std::cout << "\n";
    if (exists("time-exact.png")) std::cout << "![Exact operations: time against faces](plots/time-exact.png)\n";
    if (exists("ratio-exact.png")) std::cout << "![Exact operations: peer / meshpro](plots/ratio-exact.png)\n";
    std::cout << "\n";
  }
  if (!notes.empty()) {
    std::cout << "Notes on this run:\n\n";
    for (const auto& n : notes) std::cout << "- " << n << "\n";
    std::cout << "\n";
  }

  for (size_t family = 0; family < std::size(kFamilies); ++family) {
    std::cout << "## " << kFamilies[family].title << "\n\n" << kFamilies[family].about << "\n\n";
    std::cout << "| operation | input | faces | meshpro (s) | peer | peer (s) | peer / meshpro | peak MB meshpro / "
                 "peer | output faces meshpro / peer | notes |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& key : keys) {
      if (family_of(key.first) != family) continue;
      const auto& tools = cases[key];
      const Row* ours = nullptr;
      for (const Row* r : tools)
        if (r->tool == "meshpro") ours = r;
      std::vector<const Row*> peers;
      for (const Row* r : tools)
        if (r != ours) peers.push_back(r);
      if (peers.empty()) peers.push_back(nullptr);
      bool first = true;
      for (const Row* peer : peers) {
        std::string ratio;
        if (peer && ours && peer->status == "ok" && ours->status == "ok" && ours->seconds > 0 && peer->seconds > 0)
          ratio = fmt("%.2f", peer->seconds / ours->seconds);
        const std::string memory =
            (ours ? fmt("%.0f", ours->peak_mb) : "-") + " / " + (peer ? fmt("%.0f", peer->peak_mb) : std::string("-"));
        const std::string output = (ours ? std::to_string(ours->output_faces) : std::string("-")) + " / " +
                                   (peer ? std::to_string(peer->output_faces) : std::string("-"));
        if (first)
          std::cout << "| " << key.first << " | " << key.second << " | " << tools.front()->input_faces << " | "
                    << (ours ? seconds(ours) : "") << " |";
        else
          std::cout << "| | | | |";
        std::string note = peer ? peer->notes : "";
        // Readers: bytes per second and page faults, against the floor of the file scan.
        if (peer && ours && peer->input_bytes > 0 && ours->input_bytes > 0 && peer->seconds > 0 && ours->seconds > 0)
          note = "MB/s " + fmt("%.0f", ours->input_bytes / ours->seconds / 1e6) + " / " +
                 fmt("%.0f", peer->input_bytes / peer->seconds / 1e6) + "; page faults " +
                 std::to_string(ours->page_faults) + " / " + std::to_string(peer->page_faults);
        // The memory meshpro's operation held, against the double meshes of its inputs and output.
        if (first && ours && ours->status == "ok" && ours->double_meshes_mb > 0)
          note = "meshpro held " + fmt("%.0f", ours->operation_mb) + " MB, " +
                 fmt("%.2f", ours->operation_mb / ours->double_meshes_mb) + " x its double meshes (" +
                 fmt("%.0f", ours->double_meshes_mb) + " MB)" + (note.empty() ? "" : "; " + note);
        // An exact operation's checked rounding to doubles, as a share of its time.
        if (first && ours && ours->status == "ok" && ours->rounding_share >= 0)
          note = "rounding " + fmt("%.0f", 100 * ours->rounding_share) + "% of meshpro's time" +
                 (note.empty() ? "" : "; " + note);
        std::cout << ' ' << (peer ? peer->tool : "") << " | " << (peer ? seconds(peer) : "") << " | " << ratio << " | "
                  << memory << " | " << output << " | " << note << " |\n";
        first = false;
      }
    }
    std::cout << "\n";
  }

  // Scaling between the two largest generated spheres.
  std::cout << "## Scaling\n\nTime ~ faces^k between the two largest generated spheres; 1.0 is linear.\n\n"
               "| operation | tool | smaller (faces, s) | larger (faces, s) | k |\n|---|---|---|---|---|\n";
  std::map<std::pair<std::string, std::string>, std::vector<const Row*>> series;
  std::vector<std::pair<std::string, std::string>> series_keys;
  for (const Row& r : rows) {
    if ((r.input.rfind("sphere", 0) != 0 && r.input.rfind("quadsphere", 0) != 0) || r.status != "ok") continue;
    const auto key = std::make_pair(r.operation, r.tool);
    if (!series.count(key)) series_keys.push_back(key);
    series[key].push_back(&r);
  }
  for (const auto& key : series_keys) {
    auto& s = series[key];
    if (s.size() < 2) continue;
    std::sort(s.begin(), s.end(), [](const Row* a, const Row* b) { return a->input_faces < b->input_faces; });
    const Row* a = s[s.size() - 2];
    const Row* b = s.back();
    if (a->seconds <= 0 || b->seconds <= 0 || b->input_faces <= a->input_faces) continue;
    const double k = std::log(b->seconds / a->seconds) / std::log(double(b->input_faces) / double(a->input_faces));
    std::cout << "| " << key.first << " | " << key.second << " | " << a->input_faces << ", " << fmt("%.4f", a->seconds)
              << " | " << b->input_faces << ", " << fmt("%.4f", b->seconds) << " | " << fmt("%.2f", k) << " |\n";
  }
  bool any_quality = false;
  for (const Row& r : rows) any_quality = any_quality || r.quality >= 0;
  if (any_quality) {
    std::cout << "\n## Quality\n\nSymmetric Hausdorff distance to the input / its radius; smaller is better.\n\n"
                 "| operation | input | tool | output faces | Hausdorff / radius |\n|---|---|---|---|---|\n";
    for (const Row& r : rows)
      if (r.quality >= 0)
        std::cout << "| " << r.operation << " | " << r.input << " | " << r.tool << " | " << r.output_faces << " | "
                  << fmt("%.5f", r.quality) << " |\n";
  }
  return 0;
}
