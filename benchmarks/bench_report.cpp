// Turns the benchmarks' CSV rows into the Markdown tables of RESULTS.md: per operation and input,
// each tool's median time, the ratio peer / meshpro (above 1: meshpro is faster), peak memory and
// output size; then the scaling exponent of every operation between the two largest spheres.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Row {
  std::string operation, input, tool, status;
  size_t input_faces = 0, output_faces = 0;
  double seconds = 0, peak_mb = 0;
  double quality = -1;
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

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: bench_report results.csv\n";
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
    rows.push_back(r);
  }
  // Keyed by (operation, input) in first-seen order.
  std::vector<std::pair<std::string, std::string>> keys;
  std::map<std::pair<std::string, std::string>, std::map<std::string, Row>> table;
  std::vector<std::string> peers;
  for (const Row& r : rows) {
    const auto key = std::make_pair(r.operation, r.input);
    if (!table.count(key)) keys.push_back(key);
    table[key][r.tool] = r;
    if (r.tool != "meshpro" && std::find(peers.begin(), peers.end(), r.tool) == peers.end()) peers.push_back(r.tool);
  }
  auto cell = [](const Row* r) {
    return !r ? std::string("") : r->status != "ok" ? r->status : fmt("%.4f", r->seconds);
  };

  std::cout << "| operation | input | faces | meshpro (s) |";
  for (const auto& p : peers) std::cout << ' ' << p << " (s) | " << p << " / meshpro |";
  std::cout << " peak MB (meshpro";
  for (const auto& p : peers) std::cout << " / " << p;
  std::cout << ") | output faces |\n|---|---|---|---|";
  for (size_t i = 0; i < peers.size(); ++i) std::cout << "---|---|";
  std::cout << "---|---|\n";
  for (const auto& key : keys) {
    const auto& tools = table[key];
    const Row* ours = tools.count("meshpro") ? &tools.at("meshpro") : nullptr;
    const size_t faces = tools.begin()->second.input_faces;
    std::cout << "| " << key.first << " | " << key.second << " | " << faces << " | " << cell(ours) << " |";
    std::string memory = ours ? fmt("%.0f", ours->peak_mb) : "-";
    for (const auto& p : peers) {
      const Row* peer = tools.count(p) ? &tools.at(p) : nullptr;
      std::string ratio;
      if (peer && ours && peer->status == "ok" && ours->status == "ok" && ours->seconds > 0)
        ratio = fmt("%.2f", peer->seconds / ours->seconds);
      std::cout << ' ' << cell(peer) << " | " << ratio << " |";
      memory += " / " + (peer ? fmt("%.0f", peer->peak_mb) : std::string("-"));
    }
    std::cout << ' ' << memory << " | " << (ours ? std::to_string(ours->output_faces) : std::string("")) << " |\n";
  }

  // Scaling between the two largest generated spheres.
  std::cout << "\n### Scaling (time ~ faces^k between the two largest spheres; 1.0 is linear)\n\n"
               "| operation | tool | small (faces, s) | large (faces, s) | k |\n|---|---|---|---|---|\n";
  std::map<std::pair<std::string, std::string>, std::vector<const Row*>> series;
  std::vector<std::pair<std::string, std::string>> series_keys;
  for (const Row& r : rows) {
    if (r.input.rfind("sphere-", 0) != 0 || r.status != "ok") continue;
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
    if (a->seconds <= 0 || b->input_faces <= a->input_faces) continue;
    const double k = std::log(b->seconds / a->seconds) / std::log(double(b->input_faces) / double(a->input_faces));
    std::cout << "| " << key.first << " | " << key.second << " | " << a->input_faces << ", " << fmt("%.4f", a->seconds)
              << " | " << b->input_faces << ", " << fmt("%.4f", b->seconds) << " | " << fmt("%.2f", k) << " |\n";
  }
  bool any_quality = false;
  for (const Row& r : rows) any_quality = any_quality || r.quality >= 0;
  if (any_quality) {
    std::cout << "\n### Quality (symmetric Hausdorff distance to the input / its radius; smaller is better)\n\n"
                 "| operation | input | tool | output faces | Hausdorff / radius |\n|---|---|---|---|---|\n";
    for (const Row& r : rows)
      if (r.quality >= 0)
        std::cout << "| " << r.operation << " | " << r.input << " | " << r.tool << " | " << r.output_faces << " | "
                  << fmt("%.5f", r.quality) << " |\n";
  }
  return 0;
}
