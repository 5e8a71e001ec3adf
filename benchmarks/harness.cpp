#include "harness.h"

#include <malloc.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "cli/memory_policy.h"

namespace meshpro::bench {

Options parse_options(int argc, char** argv) {
  // The allocation policy of meshpro's main, for every tool alike (see cli/memory_policy.h).
  apply_memory_policy(argv, /*huge_pages=*/true);
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(a + " needs a value");
      return argv[++i];
    };
    if (a == "--quick")
      o.quick = true;
    else if (a == "--reps")
      o.repetitions = std::stoi(value());
    else if (a == "--csv")
      o.csv_path = value();
    else if (a == "--work")
      o.work_dir = value();
    else if (a == "--shared")
      o.shared_meshes = value();
    else if (a == "--only")
      o.only = value();
    else
      throw std::runtime_error("unknown option " + a);
  }
  if (o.quick) o.repetitions = std::min(o.repetitions, 2);
  if (o.work_dir.empty()) o.work_dir = "/tmp";
  return o;
}

size_t double_mesh_bytes(const Mesh& mesh) {
  return mesh.num_vertices() * (sizeof(Vec3) + sizeof(Index)) + mesh.num_halfedges() * 4 * sizeof(Index) +
         mesh.num_faces() * sizeof(Index);
}

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
double seconds_since(double start) { return now() - start; }

namespace {
// A "Vm...:" line of /proc/self/status, in kilobytes; 0 when missing.
size_t status_kilobytes(const char* field) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind(field, 0) == 0) return std::strtoull(line.c_str() + std::strlen(field), nullptr, 10);
  return 0;
}
// Maps every page of the program's files (its code and its libraries') into the process, before
// the case starts. A forked child does not inherit its parent's mappings of them: it faults in
// the code it runs, which counted as the operation's memory (4 MB for an exact boolean, 16 times
// the double meshes of two 1,280-face spheres) though it is the same shared code for every input.
// With the files mapped, the child's resident set grows by what the case allocates.
void map_program_files() {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    unsigned long from = 0, to = 0;
    if (std::sscanf(line.c_str(), "%lx-%lx", &from, &to) != 2) continue;
    const size_t path = line.find('/');
    if (path == std::string::npos) continue;  // anonymous: the heap, stacks
    ::madvise(reinterpret_cast<void*>(from), to - from, MADV_POPULATE_READ);
  }
}
size_t minor_faults() {
  struct rusage usage;
  ::getrusage(RUSAGE_SELF, &usage);
  return static_cast<size_t>(usage.ru_minflt);
}

// What one child reports of its repetitions: the median's figures, and the process's own.
struct ChildResult {
  double seconds = 0, quality = -1, peak_mb = 0, rounding_seconds = -1;
  size_t faces = 0, bytes = 0, held_kb = 0, mesh_bytes = 0;
  long faults = 0;  // minor page faults over all its repetitions, the program's files' not counted
  std::string verdict = "ok";
};

ChildResult run_in_child(const std::string& operation, const std::string& input, const std::string& tool,
                         const std::function<Sample()>& run, int repetitions) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
  std::cout.flush();
  malloc_trim(0);  // the child's peak memory counts the pages it inherits: start it small
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    // The program's files, mapped before the case, are not the case's memory, nor their faults its faults.
    const size_t unmapped_kb = status_kilobytes("VmRSS:"), unmapped_faults = minor_faults();
    map_program_files();
    const size_t start_kb = status_kilobytes("VmRSS:"), program_files_kb = start_kb - unmapped_kb,
                 program_files_faults = minor_faults() - unmapped_faults;
    std::vector<Sample> samples;
    try {
      for (int r = 0; r < repetitions; ++r) samples.push_back(run());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "  %s / %s / %s failed: %s\n", operation.c_str(), input.c_str(), tool.c_str(), e.what());
      ::_exit(3);
    }
    std::sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) { return a.seconds < b.seconds; });
    const Sample median = samples[samples.size() / 2];
    const size_t peak_kb = status_kilobytes("VmHWM:");
    char line[240];
    const size_t held_kb = (peak_kb > start_kb ? peak_kb - start_kb : 0) + median.held_bytes / 1024;
    const int n =
        std::snprintf(line, sizeof line, "%.9g %zu %.9g %zu %zu %zu %zu %zu %.9g\n", median.seconds,
                      median.output_faces, median.quality, median.input_bytes, held_kb, median.double_mesh_bytes,
                      program_files_kb, program_files_faults, median.rounding_seconds);
    if (::write(fds[1], line, static_cast<size_t>(n)) != n) ::_exit(4);
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string reply;
  char buffer[256];
  ssize_t n;
  while ((n = ::read(fds[0], buffer, sizeof buffer)) > 0) reply.append(buffer, static_cast<size_t>(n));
  ::close(fds[0]);
  int status = 0;
  struct rusage usage;
  ::wait4(pid, &status, 0, &usage);
  ChildResult r;
  size_t program_files_kb = 0, program_files_faults = 0;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 ||
      std::sscanf(reply.c_str(), "%lf %zu %lf %zu %zu %zu %zu %zu %lf", &r.seconds, &r.faces, &r.quality, &r.bytes,
                  &r.held_kb, &r.mesh_bytes, &program_files_kb, &program_files_faults, &r.rounding_seconds) != 9)
    r.verdict = WIFSIGNALED(status) ? "crashed" : "failed";
  r.peak_mb = (usage.ru_maxrss - static_cast<long>(program_files_kb)) / 1024.0;  // kilobytes on Linux
  r.faults = usage.ru_minflt - static_cast<long>(program_files_faults);
  return r;
}

void write_row(const Options& options, const std::string& operation, const std::string& input, size_t input_faces,
               const std::string& tool, const ChildResult& r) {
  std::printf("  %-28s %-22s %-9s %10.4f s %8.1f MB  %s\n", operation.c_str(), input.c_str(), tool.c_str(), r.seconds,
              r.peak_mb, r.verdict.c_str());
  std::fflush(stdout);
  if (options.csv_path.empty()) return;
  std::ofstream csv(options.csv_path, std::ios::app);
  csv << operation << ',' << input << ',' << input_faces << ',' << tool << ',' << r.seconds << ',' << r.peak_mb << ','
      << r.faces << ',' << options.repetitions << ',' << r.verdict << ',';
  if (r.quality >= 0) csv << r.quality;
  csv << ",," << r.bytes << ',' << r.faults / std::max(1, options.repetitions) << ',';
  if (r.mesh_bytes > 0)
    csv << r.held_kb / 1024.0 << ',' << r.mesh_bytes / (1024.0 * 1024.0);
  else
    csv << ',';
  csv << ',';
  if (r.rounding_seconds >= 0 && r.seconds > 0) csv << r.rounding_seconds / r.seconds;
  csv << '\n';
}

// Whether the case is to run, and its names fit a CSV row.
bool selected(const Options& options, const std::string& operation, const std::string& input,
              const std::vector<std::string>& tools) {
  if ((operation + " | " + input).find(options.only) == std::string::npos) return false;
  std::vector<const std::string*> fields = {&operation, &input};
  for (const std::string& tool : tools) fields.push_back(&tool);
  for (const std::string* field : fields)
    if (field->find(',') != std::string::npos)
      throw std::runtime_error("benchmark names may not contain commas (CSV): " + *field);
  return true;
}

}  // namespace

void measure(const Options& options, const std::string& operation, const std::string& input, size_t input_faces,
             const std::string& tool, const std::function<Sample()>& run) {
  if (!selected(options, operation, input, {tool})) return;
  write_row(options, operation, input, input_faces, tool,
            run_in_child(operation, input, tool, run, options.repetitions));
}

void measure_interleaved(const Options& options, const std::string& operation, const std::string& input,
                         size_t input_faces, const std::vector<Tool>& tools) {
  std::vector<std::string> names;
  for (const Tool& tool : tools) names.push_back(tool.name);
  if (!selected(options, operation, input, names)) return;
  std::vector<std::vector<ChildResult>> runs(tools.size());
  for (int r = 0; r < options.repetitions; ++r)
    for (size_t t = 0; t < tools.size(); ++t)
      runs[t].push_back(run_in_child(operation, input, tools[t].name, tools[t].run, 1));
  for (size_t t = 0; t < tools.size(); ++t) {
    std::vector<ChildResult>& mine = runs[t];
    const auto failed = std::find_if(mine.begin(), mine.end(), [](const ChildResult& r) { return r.verdict != "ok"; });
    if (failed != mine.end()) {
      write_row(options, operation, input, input_faces, tools[t].name, *failed);
      continue;
    }
    // The median repetition's figures; the peaks, as one child's peak over every repetition
    // would be, the largest; the faults, every repetition's.
    std::sort(mine.begin(), mine.end(),
              [](const ChildResult& a, const ChildResult& b) { return a.seconds < b.seconds; });
    ChildResult row = mine[mine.size() / 2];
    row.faults = 0;
    for (const ChildResult& r : mine) {
      row.peak_mb = std::max(row.peak_mb, r.peak_mb);
      row.held_kb = std::max(row.held_kb, r.held_kb);
      row.faults += r.faults;
    }
    write_row(options, operation, input, input_faces, tools[t].name, row);
  }
}

OneCpuForEveryTool::OneCpuForEveryTool() {
  cpu_set_t allowed;
  if (::sched_getaffinity(0, sizeof allowed, &allowed) != 0) return;  // then the cases run as they would
  saved_mask_.resize(sizeof allowed);
  std::memcpy(saved_mask_.data(), &allowed, sizeof allowed);
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu)
    if (CPU_ISSET(cpu, &allowed)) {
      cpu_set_t one;
      CPU_ZERO(&one);
      CPU_SET(cpu, &one);
      ::sched_setaffinity(0, sizeof one, &one);  // forked children inherit it
      return;
    }
}

OneCpuForEveryTool::~OneCpuForEveryTool() {
  if (saved_mask_.empty()) return;
  cpu_set_t allowed;
  std::memcpy(&allowed, saved_mask_.data(), sizeof allowed);
  ::sched_setaffinity(0, sizeof allowed, &allowed);
}

}  // namespace meshpro::bench
