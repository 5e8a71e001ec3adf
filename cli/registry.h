#pragma once
// The one registry of operations. `meshpro -help`, the argument parser and the viewer's menu are
// all generated from it. An operation is added in one place: the table of its family in
// cli/operations/ (one file per family, listed in cli/operations/families.h).
#include <chrono>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "approx/io/output_buffer.h"
#include "approx/mesh/mesh.h"

namespace meshpro::exact {
class ExactMesh;
}

namespace meshpro::cli {

enum class ParamType { Real, Int, File, Choice };

struct Param {
  std::string name;
  ParamType type;
  std::vector<std::string> choices = {};  // the words a Choice parameter accepts
  // The values a number accepts, checked when the command line is parsed (before any work): the
  // one place parameters are validated; the library's own checks only guard its preconditions.
  // NonZeroDirection: this parameter and the next two form a vector that must not be zero.
  // Count: a whole number from 1 to 1000000.
  enum class Bound {
    Any,
    NonNegative,
    Positive,
    UnitInterval,
    AtMostHalf,
    PositiveAtMostHalf,
    Count,
    NonZeroDirection
  };
  Bound bound = Bound::Any;
};

// One parsed parameter value: a number, or a mesh read from a file parameter.
struct Argument {
  double number = 0;
  long long integer = 0;                    // an Int parameter, exactly (number may round it)
  std::string text;                         // the parameter as written (the path, the chosen word)
  std::shared_ptr<const PolygonSoup> soup;  // the file as read, points in file order
  std::shared_ptr<const Mesh> mesh;         // the mesh built from it; both loaded before any work
};

// The state every operation works on.
struct Context {
  static constexpr uint64_t kDefaultSeed = 426;  // fixed, so runs repeat
  Mesh mesh;
  std::mt19937_64 rng{kDefaultSeed};
  bool verbose = false;
  std::ostream* report = nullptr;  // where -info writes (standard output in meshpro)
  std::ostream* log = nullptr;     // where -v writes (standard error in meshpro)
  // What reading the input repaired, while the working mesh is still the input.
  BuildReport input_repairs;
  bool mesh_is_input = true;
  // The input's faces as the file gave them, kept while the working mesh is the input and only
  // when the reader's repairs changed how faces meet (see exact_working_solid).
  std::shared_ptr<const PolygonSoup> input_soup;
  // Set while the working mesh is the result of exact operations; `mesh` is stale then.
  // Consecutive exact operations hand it on, and it is rounded to doubles once, checked, when a
  // double-precision operation or the output needs them.
  std::shared_ptr<exact::ExactMesh> exact_mesh;
  std::string exact_producer;  // the exact operation that made it, named if rounding fails
  // How the booleans that follow are computed (-boolean), and the voxel path's settings.
  enum class BooleanMethod { Exact, Voxel, Auto };
  static constexpr double kDefaultVoxelSize = 0.01;  // x radius: sphere u sphere loses under 0.1%
  BooleanMethod boolean_method = BooleanMethod::Exact;
  double voxel_size = kDefaultVoxelSize;  // x radius of the working mesh
  double voxel_adaptivity = 0;
  bool voxel_triangles = false;
  // How the output's text formats write reals (-hexfloat).
  RealNotation output_notation = RealNotation::ShortestDecimal;
};

using Arguments = std::vector<Argument>;

struct Operation {
  std::string name;  // without the leading '-'
  std::vector<Param> params;
  std::string help;  // one line
  std::function<void(Context&, const Arguments&)> run;
  bool changes_mesh = true;  // false for reports and settings (-info, -seed)
  // Which form of the working mesh the operation reads: the double one (an exact working mesh
  // is rounded first), the exact one (converted from doubles if need be), or neither (-seed).
  enum class Uses { Doubles, Exact, Nothing };
  Uses uses = Uses::Doubles;
};

const std::vector<Operation>& operations();

// The one function through which operations and the pipeline write to the log (standard error in
// meshpro): "meshpro: -op: text" under -v, or "meshpro: warning: text" always (op empty: no prefix).
enum class LogLevel { Verbose, Warning };
void log_line(Context& context, const std::string& op, const std::string& text, LogLevel level = LogLevel::Verbose);
// What rebuilding the mesh from a soup repaired, under -v ("" when nothing).
void log_repairs(Context& context, const std::string& op, const BuildReport& report);

// Rounds the exact working mesh into Context::mesh (checked; see exact::round_to_mesh) and drops
// it. Nothing to do when there is none.
void settle_exact_mesh(Context& context);

// Seconds from t0 to now, for -v's timings, and the same as text ("0.123 s").
double seconds_since(std::chrono::steady_clock::time_point t0);
std::string elapsed_text(std::chrono::steady_clock::time_point t0);
// The working mesh as an exact mesh, made from the double one (which moves into it, leaving
// Context::mesh empty until settle_exact_mesh) if it is not exact yet.
exact::ExactMesh& exact_working_mesh(Context& context);
// The same for the operations that read a solid's meaning from its faces (the exact booleans and
// -fixintersections): while the working mesh is still the input, the faces as the file gave them
// when the reader's repairs opened a surface those faces close (see exact::exact_faces_as_given).
exact::ExactMesh& exact_working_solid(Context& context);
// The same choice for a file operand; `as_given` says which was taken.
exact::ExactMesh exact_solid(const Mesh& mesh, const PolygonSoup* as_read, bool* as_given = nullptr);
// Whether the file's own faces cancel pairwise (every face has a reversed copy: a double-sided
// export), so that the reader's mesh, which kept one face of each pair, is not what the file means.
bool read_as_double_sided(const Mesh& mesh, const PolygonSoup* as_read);
const Operation* find_operation(std::string_view name);  // name without '-'; nullptr if unknown

// "-rotate angle px py pz vx vy vz   rotate by ..." for every operation.
std::string help_text();
// The same list as a Markdown table (| op | parameters | what it does |), for the README.
std::string markdown_table();
// The man page (troff), generated from the same registry, so it cannot drift: meshpro -help man.
std::string man_page();
// Bash completion of operation names (and of file names elsewhere), from the same registry:
// meshpro -help bash.
std::string bash_completion();
// "angle px py pz ..." of one operation.
std::string parameter_list(const Operation& op);

}  // namespace meshpro::cli
