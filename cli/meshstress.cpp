// meshstress OUT_DIR [-cases N] [-seed S] [-method exact|voxel|auto|all] [-ops union,intersect,subtract]
//            [-family boxes]
// Generates seeded near-coplanar boolean cases, runs A u B, A n B, A - B and B - A through the
// chosen paths, checks every result exactly (closed, oriented, edge-manifold, no crossings, no
// zero-area faces; the volume identities exactly before rounding and to 1e-9 after), and writes
// OUT_DIR/report.md, OUT_DIR/index.html and every input and result under OUT_DIR/results/. The
// boxes cases also run A's self-union (-fixintersections), and every result's volume is checked
// against the union of the boxes computed apart (cli/stress_cases.h).
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "approx/analysis/mesh_report.h"
#include "approx/common/errors.h"
#include "approx/common/progress.h"
#include "approx/io/mesh_io.h"
#include "cli/registry.h"
#include "cli/stress_cases.h"
#include "cli/version.h"
#include "exact/boolean.h"
#include "exact/exact_mesh.h"
#include "exact/rounding.h"
#include "exact/self_intersection_removal.h"
#include "exact/self_intersections.h"
#include "voxel/level_set_operations.h"

namespace {
using namespace meshpro;
namespace fs = std::filesystem;

enum class Verdict { Valid, Refused, Invalid };
const char* verdict_name(Verdict v) {
  return v == Verdict::Valid ? "valid" : v == Verdict::Refused ? "refused" : "invalid";
}

struct Options {
  bool version = false;  // -version, --version: print it and exit
  std::string out_dir;
  size_t cases = 120;
  uint64_t seed = 426;
  std::vector<std::string> methods = {"exact"};
  std::vector<std::string> ops = {"union", "intersect", "subtract"};
  bool only_boxes = false;  // -family boxes
};

[[noreturn]] void usage(const std::string& why) {
  throw UsageError(why +
                   " (usage: meshstress OUT_DIR [-cases N] [-seed S] [-method exact|voxel|auto|all] "
                   "[-ops union,intersect,subtract] [-family boxes]; meshstress -version)");
}

unsigned long long parse_count(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || *end != '\0' || errno == ERANGE)
    usage(flag + " needs a whole number, got '" + text + "'");
  return v;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(arg + " needs a value");
      return argv[++i];
    };
    if (cli::is_version_flag(arg)) {
      o.version = true;
      return o;
    }
    if (arg == "-cases") {
      o.cases = parse_count(arg, value());
      if (o.cases == 0) usage("-cases must be at least 1");
    } else if (arg == "-seed") {
      o.seed = parse_count(arg, value());
    } else if (arg == "-method") {
      const std::string m = value();
      if (m == "all")
        o.methods = {"exact", "voxel", "auto"};
      else if (m == "exact" || m == "voxel" || m == "auto")
        o.methods = {m};
      else
        usage("-method must be exact, voxel, auto or all, got '" + m + "'");
    } else if (arg == "-ops") {
      o.ops.clear();
      std::stringstream list(value());
      for (std::string op; std::getline(list, op, ',');) {
        if (op != "union" && op != "intersect" && op != "subtract")
          usage("-ops takes union, intersect and subtract, got '" + op + "'");
        o.ops.push_back(op);
      }
    } else if (arg == "-family") {
      const std::string f = value();
      if (f != "boxes") usage("-family takes boxes, got '" + f + "'");
      o.only_boxes = true;
    } else if (arg.size() > 1 && arg[0] == '-') {
      usage("unknown option '" + arg + "'");
    } else if (o.out_dir.empty()) {
      o.out_dir = arg;
    } else {
      usage("unexpected argument '" + arg + "'");
    }
  }
  if (o.out_dir.empty()) usage("expected OUT_DIR");
  return o;
}

// One boolean of one case through one path.
struct Run {
  std::string method, op;  // op: "union", "intersect", "A - B", "B - A"
  std::string file;        // result file name in the case's folder ("" when refused or failed)
  Verdict verdict = Verdict::Valid;
  std::string detail;  // the refusal, or the defect
  double seconds = 0;
  double volume = 0;  // of the result as written
  bool has_exact = false;
  exact::ExactScalar exact_volume;
};

struct CaseResult {
  std::string family, name;
  std::vector<Run> runs;
  Verdict verdict = Verdict::Valid;
  std::string detail;
  double seconds = 0;
};

struct OpSpec {
  std::string label, file_stem;
  BooleanOp op;
  bool swapped;  // B op A
};

std::vector<OpSpec> op_specs(const std::vector<std::string>& ops) {
  std::vector<OpSpec> specs;
  for (const std::string& op : ops) {
    if (op == "union") specs.push_back({"union", "union", BooleanOp::Union, false});
    if (op == "intersect") specs.push_back({"intersect", "intersect", BooleanOp::Intersection, false});
    if (op == "subtract") {
      specs.push_back({"A - B", "a_minus_b", BooleanOp::Difference, false});
      specs.push_back({"B - A", "b_minus_a", BooleanOp::Difference, true});
    }
  }
  return specs;
}

// Writes the result and checks the file as written.
void write_and_check(const Mesh& result, const fs::path& path, Run& run) {
  write_mesh(result, path.string());
  run.file = path.filename().string();
  const PolygonSoup soup = read_soup(path.string());
  run.volume = report_mesh(Mesh::from_soup(soup, nullptr, true)).volume;
  run.detail = cli::solid_defect(soup);
  if (!run.detail.empty()) run.verdict = Verdict::Invalid;
}

// Runs one boolean: `compute` returns the result (filling what else it knows into the run); the
// result is written and checked. A refusal is a PreconditionError; any other exception is a defect.
template <class Compute>
Run guarded_run(const std::string& method, const OpSpec& spec, const fs::path& file, Compute compute) {
  Run run;
  run.method = method;
  run.op = spec.label;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const Mesh result = compute(run);
    run.seconds = cli::seconds_since(t0);
    write_and_check(result, file, run);
  } catch (const PreconditionError& e) {
    run.verdict = Verdict::Refused;
    run.detail = e.what();
  } catch (const std::exception& e) {
    run.verdict = Verdict::Invalid;
    run.detail = std::string("an exception escaped: ") + one_line(e.what());
  }
  if (run.seconds == 0) run.seconds = cli::seconds_since(t0);
  return run;
}

Run run_exact(const Mesh& a, const Mesh& b, const OpSpec& spec, const fs::path& folder) {
  const Mesh& first = spec.swapped ? b : a;
  const Mesh& second = spec.swapped ? a : b;
  return guarded_run("exact", spec, folder / ("exact_" + spec.file_stem + ".off"), [&](Run& run) {
    exact::ExactMesh x(first), y(second);
    exact::SolidOperand p{&x, "A"}, q{&y, "B"};
    exact::checked_boolean(p, q, spec.op);
    run.exact_volume = exact::exact_volume(x);
    run.has_exact = true;
    return exact::round_to_mesh(x, spec.label);
  });
}

// A's self-union, as -fixintersections computes it: the surface where A's winding number is positive.
Run run_self_union(const Mesh& a, const fs::path& folder) {
  const OpSpec spec{"self-union of A", "self_union_a", BooleanOp::Union, false};
  return guarded_run("exact", spec, folder / ("exact_" + spec.file_stem + ".off"), [&](Run& run) {
    exact::ExactMesh x(a);
    exact::fix_self_intersections(x);
    run.exact_volume = exact::exact_volume(x);
    run.has_exact = true;
    return exact::round_to_mesh(x, "fixintersections");
  });
}

// Each valid exact result against the volume known apart: "" when every one is within tolerance.
std::string expected_volume_defect(const std::vector<Run>& runs, const cli::ExpectedVolumes& e) {
  const std::map<std::string, double> expected = {{"union", e.union_ab},
                                                  {"intersect", e.intersection},
                                                  {"A - B", e.a_minus_b},
                                                  {"B - A", e.b_minus_a},
                                                  {"self-union of A", e.a}};
  std::string defect;
  for (const Run& r : runs) {
    if (r.method == "voxel" || r.verdict != Verdict::Valid) continue;
    const double want = expected.at(r.op);
    const double tolerance = e.relative_tolerance * (want > 0 ? want : std::max(e.a, e.b));
    if (std::abs(r.volume - want) <= tolerance) continue;
    std::ostringstream s;
    s << std::setprecision(17) << r.op << " has volume " << r.volume << ", the boxes' " << want;
    defect += (defect.empty() ? "" : "; ") + s.str();
  }
  return defect;
}

Run run_voxel(const Mesh& a, const Mesh& b, const OpSpec& spec, const fs::path& folder, double voxel_size,
              const std::string& method = "voxel") {
  voxel::VoxelSettings s;
  s.voxel_size = voxel_size;
  s.operation = spec.label;
  s.check = exact::zero_area_or_crossing_defect;
  return guarded_run(method, spec, folder / (method + "_" + spec.file_stem + ".off"), [&](Run&) {
    return spec.swapped ? voxel::voxel_boolean(b, a, spec.op, s) : voxel::voxel_boolean(a, b, spec.op, s);
  });
}

// The identities on the exact results (exactly) and on the written ones (to 1e-9 of the operands'
// volume): U + I = A + B, (A - B) + I = A, (B - A) + I = B. "" when they hold or cannot be formed.
std::string identity_defect(const std::vector<Run>& runs, const std::string& method, const exact::ExactScalar& va,
                            const exact::ExactScalar& vb, double da, double db) {
  std::map<std::string, const Run*> valid;
  for (const Run& r : runs)
    if (r.method == method && r.verdict == Verdict::Valid) valid[r.op] = &r;
  const auto has = [&](const char* op) { return valid.count(op) > 0; };
  const double tolerance = 1e-9 * (std::abs(da) + std::abs(db));
  std::string defect;
  auto check = [&](const char* name, const Run& x, const Run& y, const exact::ExactScalar& ex, double dx) {
    if (method == "exact" && x.has_exact && y.has_exact && !(x.exact_volume + y.exact_volume == ex))
      defect += std::string(defect.empty() ? "" : "; ") + name + " fails exactly before rounding";
    const double error = x.volume + y.volume - dx;
    if (method == "exact" && std::abs(error) > tolerance) {
      std::ostringstream s;
      s << name << " fails after rounding by " << error;
      defect += (defect.empty() ? "" : "; ") + s.str();
    }
  };
  if (has("union") && has("intersect"))
    check("vol(A u B) + vol(A n B) = vol(A) + vol(B)", *valid["union"], *valid["intersect"], va + vb, da + db);
  if (has("A - B") && has("intersect"))
    check("vol(A - B) + vol(A n B) = vol(A)", *valid["A - B"], *valid["intersect"], va, da);
  if (has("B - A") && has("intersect"))
    check("vol(B - A) + vol(A n B) = vol(B)", *valid["B - A"], *valid["intersect"], vb, db);
  return defect;
}

std::string html_escape(const std::string& text) {
  std::string out;
  for (const char c : text) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

// meshpro's command line that redoes a run by hand.
std::string command_line(const std::string& meshpro, const fs::path& folder, const Run& run) {
  const bool swapped = run.op == "B - A";
  const std::string op = run.op == "union" ? "-union" : run.op == "intersect" ? "-intersect" : "-subtract";
  const std::string method = run.method == "exact" ? "" : " -boolean " + run.method;
  const std::string first = (folder / (swapped ? "B.off" : "A.off")).string(),
                    second = (folder / (swapped ? "A.off" : "B.off")).string();
  const std::string out = (folder / (run.file.empty() ? run.method + "_result.off" : run.file)).string();
  if (run.op == "self-union of A") return meshpro + " " + first + " " + out + " -fixintersections";
  return meshpro + " " + first + " " + out + method + " " + op + " " + second;
}

int run(int argc, char** argv) {
  const Options o = parse(argc, argv);
  if (o.version) {
    std::cout << cli::version_line("meshstress") << "\n";
    return 0;
  }
  std::cout << cli::version_line("meshstress") << "\n";
  const fs::path out_dir = fs::absolute(o.out_dir);
  const fs::path results = out_dir / "results", images = out_dir / "images";
  fs::create_directories(results);
  fs::create_directories(images);
  const fs::path here = fs::canonical("/proc/self/exe").parent_path();
  const std::string meshpro = (here / "meshpro").string(), meshview = (here / "meshview").string();
  const std::vector<cli::StressCase> cases =
      cli::stress_cases(o.cases, o.seed, MESHPRO_DATA_DIR "/meshes", o.only_boxes);
  const std::vector<OpSpec> specs = op_specs(o.ops);

  std::vector<CaseResult> outcomes;
  {
    Progress progress("meshstress: " + std::to_string(cases.size()) + " cases");
    for (size_t k = 0; k < cases.size(); ++k) {
      const cli::StressCase& c = cases[k];
      progress.update(static_cast<double>(k) / cases.size());
      CaseResult out;
      out.family = c.family;
      out.name = c.name;
      const auto t0 = std::chrono::steady_clock::now();
      const fs::path folder = results / c.name;
      fs::create_directories(folder);
      write_mesh(c.a, (folder / "A.off").string());
      write_mesh(c.b, (folder / "B.off").string());
      // The operands as written, exactly: what meshpro reads back.
      const Mesh a = read_mesh((folder / "A.off").string()), b = read_mesh((folder / "B.off").string());
      const exact::ExactScalar va = exact::exact_volume(exact::ExactMesh(a)),
                               vb = exact::exact_volume(exact::ExactMesh(b));
      const double da = report_mesh(a).volume, db = report_mesh(b).volume;
      const double voxel_size = 0.01 * bounding_box(a).radius();
      for (const std::string& method : o.methods)
        for (const OpSpec& spec : specs) {
          if (method == "exact") out.runs.push_back(run_exact(a, b, spec, folder));
          if (method == "voxel") out.runs.push_back(run_voxel(a, b, spec, folder, voxel_size));
          if (method == "auto") {
            Run r = run_exact(a, b, spec, folder);
            if (r.verdict == Verdict::Refused) r = run_voxel(a, b, spec, folder, voxel_size, "auto");
            r.method = "auto";
            out.runs.push_back(r);
          }
        }
      if (c.expected) {
        if (std::count(o.methods.begin(), o.methods.end(), "exact")) out.runs.push_back(run_self_union(a, folder));
        // An operand's own volume counts its overlapping boxes twice: the identities do not apply,
        // the boxes' volumes do.
        const std::string defect = expected_volume_defect(out.runs, *c.expected);
        if (!defect.empty()) out.verdict = Verdict::Invalid, out.detail = defect;
      } else {
        for (const std::string& method : o.methods) {
          const std::string defect = identity_defect(out.runs, method, va, vb, da, db);
          if (!defect.empty()) out.verdict = Verdict::Invalid, out.detail = method + ": " + defect;
        }
      }
      for (const Run& r : out.runs) {
        if (r.verdict == Verdict::Invalid && out.verdict != Verdict::Invalid)
          out.verdict = Verdict::Invalid, out.detail = r.method + " " + r.op + ": " + r.detail;
        if (r.verdict == Verdict::Refused && out.verdict == Verdict::Valid)
          out.verdict = Verdict::Refused, out.detail = r.method + " " + r.op + ": " + r.detail;
      }
      out.seconds = cli::seconds_since(t0);
      outcomes.push_back(std::move(out));
    }
  }

  // The voxel volumes against the exact ones, where both exist.
  std::map<std::string, std::map<std::string, double>> exact_volumes;  // case -> op -> volume
  for (const CaseResult& c : outcomes)
    for (const Run& r : c.runs)
      if (r.method == "exact" && r.verdict == Verdict::Valid) exact_volumes[c.name][r.op] = r.volume;

  size_t valid = 0, refused = 0, invalid = 0;
  for (const CaseResult& c : outcomes)
    (c.verdict == Verdict::Valid ? valid : c.verdict == Verdict::Refused ? refused : invalid) += 1;

  // Images: every refused or invalid case, and the first case of each family, when meshview and a
  // display are there.
  const bool can_render = std::getenv("DISPLAY") && *std::getenv("DISPLAY") && fs::exists(meshview);
  std::map<std::string, std::string> image_of;  // case -> image file
  if (can_render) {
    std::map<std::string, bool> family_shown;
    for (const CaseResult& c : outcomes) {
      if (c.verdict == Verdict::Valid && family_shown[c.family]) continue;
      family_shown[c.family] = true;
      std::string shown = "A.off";
      for (const Run& r : c.runs)
        if (!r.file.empty()) {
          shown = r.file;
          break;
        }
      const fs::path image = images / (c.name + ".png");
      const std::string command = meshview + " '" + (results / c.name / shown).string() +
                                  "' -keys E -image_size 200 -output_image '" + image.string() +
                                  "' -exit_immediately > /dev/null 2>&1";
      if (std::system(command.c_str()) == 0) image_of[c.name] = "images/" + image.filename().string();
    }
  }

  std::ofstream md(out_dir / "report.md");
  md << "# meshstress report\n\n" << cases.size() << " cases (seed " << o.seed << "), methods:";
  for (const auto& m : o.methods) md << " " << m;
  md << "; operations:";
  for (const auto& s : specs) md << " " << s.label << ";";
  md << " voxel edge 0.01 x the radius of A.\n\n**" << valid << " valid, " << refused << " refused, " << invalid
     << " invalid.** A case is valid when every result is a closed, oriented, edge-manifold solid free of zero-area "
        "and crossing faces (exact predicates, on the file as written) and the volume identities hold (exactly "
        "before rounding, to 1e-9 of the operands' volumes after).\n\n";
  std::vector<std::string> families;
  for (const CaseResult& c : outcomes)
    if (std::find(families.begin(), families.end(), c.family) == families.end()) families.push_back(c.family);
  md << "| family | cases | valid | refused | invalid | time (s) |\n|---|---|---|---|---|---|\n";
  for (const std::string& f : families) {
    size_t n = 0, v = 0, r = 0, i = 0;
    double t = 0;
    for (const CaseResult& c : outcomes)
      if (c.family == f)
        ++n, t += c.seconds, (c.verdict == Verdict::Valid ? v : c.verdict == Verdict::Refused ? r : i) += 1;
    md << "| " << f << " | " << n << " | " << v << " | " << r << " | " << i << " | " << std::fixed
       << std::setprecision(2) << t << std::defaultfloat << " |\n";
  }
  md << "\n## Every case\n\nInputs and results are under `results/CASE/`; each line of a case redoes one run by "
        "hand.\n";
  for (const std::string& f : families) {
    md << "\n### " << f << "\n\n| case | verdict | detail |\n|---|---|---|\n";
    for (const CaseResult& c : outcomes)
      if (c.family == f) md << "| `" << c.name << "` | " << verdict_name(c.verdict) << " | " << c.detail << " |\n";
    for (const CaseResult& c : outcomes) {
      if (c.family != f) continue;
      md << "\n`" << c.name << "`:\n\n";
      for (const Run& r : c.runs) {
        md << "- " << r.method << " " << r.op << ": " << verdict_name(r.verdict);
        if (r.verdict == Verdict::Valid) {
          md << ", volume " << std::setprecision(12) << r.volume << std::defaultfloat;
          const auto e = exact_volumes.find(c.name);
          if (r.method != "exact" && e != exact_volumes.end() && e->second.count(r.op))
            md << " (exact " << std::setprecision(12) << e->second.at(r.op) << std::defaultfloat << ")";
        } else {
          md << " (" << r.detail << ")";
        }
        md << ", " << std::fixed << std::setprecision(3) << r.seconds << std::defaultfloat << " s: `"
           << command_line(meshpro, results / c.name, r) << "`\n";
      }
    }
  }

  std::ofstream html(out_dir / "index.html");
  html << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>meshstress</title><style>"
          "body{font-family:sans-serif} figure{display:inline-block;margin:6px;width:210px;vertical-align:top} "
          "figcaption{font-size:0.8em} .invalid{color:#b00} .refused{color:#a60}</style></head><body>\n"
       << "<h1>meshstress</h1><p>" << cases.size() << " cases, " << valid << " valid, " << refused << " refused, "
       << invalid << " invalid; the tables and command lines are in <a href=\"report.md\">report.md</a>.</p>\n";
  if (!can_render) html << "<p>No images: meshview needs a display (run under xvfb-run).</p>\n";
  for (const CaseResult& c : outcomes) {
    const auto image = image_of.find(c.name);
    if (image == image_of.end()) continue;
    html << "<figure><img src=\"" << image->second << "\" width=\"200\"><figcaption class=\"" << verdict_name(c.verdict)
         << "\">" << html_escape(c.name) << ": " << verdict_name(c.verdict) << "<br>" << html_escape(c.detail)
         << "</figcaption></figure>\n";
  }
  html << "</body></html>\n";

  std::cout << "meshstress: " << cases.size() << " cases, " << valid << " valid, " << refused << " refused, " << invalid
            << " invalid\n";
  return invalid == 0 ? 0 : 1;
}
}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const Error& e) {
    std::cerr << "meshstress: error: " << e.what() << "\n";
    return e.exit_code();
  } catch (const std::exception& e) {
    std::cerr << "meshstress: error: " << one_line(e.what()) << "\n";
    return 3;
  }
}
