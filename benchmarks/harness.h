#pragma once
// The benchmark harness: each case runs in a forked child, so its peak memory is its own, and
// reports the median of its repetitions. Rows go to a CSV that bench_report turns into Markdown.
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "approx/mesh/mesh.h"

namespace meshpro::bench {

struct Options {
  bool quick = false;  // small inputs and few repetitions: keeps the benchmarks running in ctest
  int repetitions = 5;
  std::string csv_path;       // rows are appended here
  std::string work_dir;       // scratch files (inputs written in each format)
  std::string shared_meshes;  // ../shared/meshes/real when present, else ""
  std::string only;           // run only the cases whose "operation | input" contains this
};
// Parses --quick, --reps N, --csv PATH, --work DIR, --shared DIR, --only TEXT.
Options parse_options(int argc, char** argv);

// One run of a case: the seconds of the part being measured and the output's face count.
struct Sample {
  double seconds = 0;
  size_t output_faces = 0;
  double quality = -1;           // an operation's own quality figure (e.g. Hausdorff / radius); -1 when none
  double rounding_seconds = -1;  // an exact operation's checked rounding to doubles, part of seconds; -1 when none
  size_t input_bytes = 0;        // the size of the file a reader read, for its bytes per second; 0 when none
  // For the memory of an operation, stated against the double meshes of its inputs and output
  // (double_mesh_bytes; 0 when not stated): what it holds is what its process's peak rose by
  // during the runs, plus the inputs it reads where the caller keeps them (held_bytes), as the
  // pipeline keeps its working mesh and operands.
  size_t double_mesh_bytes = 0, held_bytes = 0;
};

// The bytes of a double mesh's arrays: positions and vertex halfedges, four indices per halfedge,
// one per face.
size_t double_mesh_bytes(const Mesh& mesh);

// Times `run` `repetitions` times in a child process and appends a CSV row
// operation,input,input_faces,tool,median_seconds,peak_rss_mb,output_faces,repetitions,status,quality,
// notes,input_bytes,page_faults,operation_mb,double_meshes_mb,rounding_share: the child's minor page faults per
// repetition (set-up included), and when the run states double_mesh_bytes, the memory the
// operation held (how far the child's peak rose above what it started with, plus held_bytes) and
// the double meshes, in MB; and when the run states rounding_seconds, the rounding's share of the
// median repetition's time.
// A case that fails (throws, crashes or returns false) is recorded with its status, not dropped.
void measure(const Options& options, const std::string& operation, const std::string& input, size_t input_faces,
             const std::string& tool, const std::function<Sample()>& run);

// A tool of a case measured with measure_interleaved.
struct Tool {
  std::string name;
  std::function<Sample()> run;
};

// The same rows as measure, one per tool, with the tools' repetitions taken in turn (each in a
// child of its own: the first tool, the second, ..., then the first again), so that the machine
// slowing down during a case weighs on every tool alike: for the cases whose ratio a target
// is stated on. Measured one after the other, two tools that take the same time on two 82k-face
// spheres were 1.57x apart in a full run and 0.95-1.05x apart in five runs of the case alone.
void measure_interleaved(const Options& options, const std::string& operation, const std::string& input,
                         size_t input_faces, const std::vector<Tool>& tools);

// While one lives, the cases measured run on one CPU, the first this process may use: for cases
// whose every tool runs on one thread. The CPUs of a virtual machine can differ in speed (by 40%
// on the one RESULTS.md was measured on), and the scheduler puts each forked child on either, so
// two tools' ratio depended on where each landed; on one CPU they are compared on equal terms.
class OneCpuForEveryTool {
 public:
  OneCpuForEveryTool();
  ~OneCpuForEveryTool();
  OneCpuForEveryTool(const OneCpuForEveryTool&) = delete;
  OneCpuForEveryTool& operator=(const OneCpuForEveryTool&) = delete;

 private:
  std::vector<unsigned char> saved_mask_;  // the CPU set before (empty if unknown), restored at the end
};

// Seconds since `start` (steady clock), for timing the measured part inside `run`.
double seconds_since(double start);
double now();

struct NamedInput {
  std::string name;
  std::string path;  // a file in one of the formats, or "" for inputs made in code
};

}  // namespace meshpro::bench
