#include "cli/registry.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ostream>
#include <sstream>
#include <utility>

#include "approx/analysis/reversed_copies.h"
#include "cli/operations/families.h"
#include "exact/boolean.h"
#include "exact/exact_mesh.h"
#include "exact/rounding.h"

namespace meshpro::cli {

namespace {

// The families in the order of -help; each is one table in cli/operations/.
std::vector<Operation> make_registry() {
  std::vector<Operation> ops;
  for (auto family :
       {warps_operations, filters_operations, remeshing_operations, subdivision_operations, surfaces_operations,
        analysis_operations, repair_operations, boolean_crop_operations, voxel_operations}) {
    std::vector<Operation> members = family();
    ops.insert(ops.end(), std::make_move_iterator(members.begin()), std::make_move_iterator(members.end()));
  }
  return ops;
}

}  // namespace

void log_line(Context& c, const std::string& op, const std::string& text, LogLevel level) {
  if (!c.log || text.empty()) return;
  if (level == LogLevel::Warning)
    *c.log << "meshpro: warning: " << text << "\n";
  else if (c.verbose)
    *c.log << "meshpro: " << (op.empty() ? "" : "-" + op + ": ") << text << "\n";
}

void log_repairs(Context& c, const std::string& op, const BuildReport& report) {
  if (report.any_repair()) log_line(c, op, "rebuilding the mesh: " + report.summary());
}

void settle_exact_mesh(Context& c) {
  if (!c.exact_mesh) return;
  exact::RoundingReport report;
  const auto start = std::chrono::steady_clock::now();
  // Moved out when no one else holds it: a result that rounding left as it was is then not copied.
  c.mesh = c.exact_mesh.use_count() == 1 ? exact::round_to_mesh(std::move(*c.exact_mesh), c.exact_producer, &report)
                                         : exact::round_to_mesh(*c.exact_mesh, c.exact_producer, &report);
  c.exact_mesh.reset();
  // Checking what rounding broke can take long on results with many constructed points: say so.
  const std::string summary = report.summary();
  log_line(c, c.exact_producer,
           "rounding to double, checked exactly: " + elapsed_text(start) + (summary.empty() ? "" : ", " + summary));
  for (const std::string& line : report.vanished_shells) log_line(c, c.exact_producer, line, LogLevel::Warning);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string elapsed_text(std::chrono::steady_clock::time_point t0) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f s", seconds_since(t0));
  return text;
}

exact::ExactMesh& exact_working_mesh(Context& c) {
  // The double mesh moves in: until the exact mesh is rounded back into it, nothing reads it.
  if (!c.exact_mesh) c.exact_mesh = std::make_shared<exact::ExactMesh>(std::move(c.mesh));
  return *c.exact_mesh;
}

bool read_as_double_sided(const Mesh& mesh, const PolygonSoup* as_read) {
  // The reader drops a face on the corners of an earlier one: only then can the faces cancel.
  return as_read && mesh.num_faces() < as_read->num_faces() && every_face_has_reversed_copy(*as_read);
}

exact::ExactMesh exact_solid(const Mesh& mesh, const PolygonSoup* as_read, bool* as_given) {
  if (as_given) *as_given = false;
  exact::ExactMesh repaired(mesh);
  if (!as_read || (exact::closed_in_winding_sense(repaired) && !read_as_double_sided(mesh, as_read))) return repaired;
  exact::ExactMesh given = exact::exact_faces_as_given(*as_read);
  if (!exact::closed_in_winding_sense(given)) return repaired;
  if (as_given) *as_given = true;
  return given;
}

exact::ExactMesh& exact_working_solid(Context& c) {
  if (!c.exact_mesh)
    c.exact_mesh =
        std::make_shared<exact::ExactMesh>(exact_solid(c.mesh, c.mesh_is_input ? c.input_soup.get() : nullptr));
  return *c.exact_mesh;
}

const std::vector<Operation>& operations() {
  static const std::vector<Operation> registry = make_registry();
  return registry;
}

const Operation* find_operation(std::string_view name) {
  for (const Operation& op : operations())
    if (op.name == name) return &op;
  return nullptr;
}

std::string parameter_list(const Operation& op) {
  std::string s;
  for (const Param& p : op.params) {
    if (!s.empty()) s += ' ';
    if (p.type != ParamType::Choice) {
      s += p.name;
      continue;
    }
    for (size_t k = 0; k < p.choices.size(); ++k) s += (k ? "|" : "") + p.choices[k];
  }
  return s;
}

std::string markdown_table() {
  std::string s = "| operation | parameters | what it does |\n|---|---|---|\n";
  auto escape_bars = [](std::string text) {
    for (size_t at = text.find('|'); at != std::string::npos; at = text.find('|', at + 2)) text.replace(at, 1, "\\|");
    return text;
  };
  for (const Operation& op : operations())
    s += "| `-" + op.name + "` | " + escape_bars(parameter_list(op)) + " | " + op.help + " |\n";
  return s;
}

namespace {
// The flags, which are not operations: what -help, the man page and the completion list.
struct Flag {
  const char* name;
  const char* help;
};
const std::vector<Flag>& flags() {
  static const std::vector<Flag> list = {
      {"-help",
       "print every operation with its parameters (-help markdown: as the README's table; -help man: the man page; "
       "-help bash: the bash completion)"},
      {"-v", "print the version, then per-operation timing and mesh counts on standard error"},
      {"-version", "print the version and the commit built, and exit"},
  };
  return list;
}
}  // namespace

std::string help_text() {
  std::ostringstream out;
  out << "usage: meshpro IN OUT [-op [param ...]] ...\n"
         "  IN: .off .ray .obj .ply .stl, or an image (.png .jpg .ppm) read as a height field\n"
         "  OUT: .off .ray .obj .ply (binary) .stl (binary), or - for OFF on standard output\n"
         "  'x radius' parameters are multiplied by half the bounding-box diagonal of the working mesh\n\n"
         "operations, applied in the order given:\n";
  size_t width = 0;
  for (const Operation& op : operations()) width = std::max(width, op.name.size() + 2 + parameter_list(op).size());
  for (const Operation& op : operations()) {
    std::string head = "-" + op.name;
    const std::string params = parameter_list(op);
    if (!params.empty()) head += " " + params;
    out << "  " << head << std::string(width + 2 - head.size(), ' ') << op.help << "\n";
  }
  out << "\nflags:\n";
  for (const Flag& flag : flags())
    out << "  " << flag.name << std::string(width + 2 - std::strlen(flag.name), ' ') << flag.help << "\n";
  out << "\nexit codes: 0 success, 1 usage, 2 unreadable or malformed input, 3 an operation's precondition "
         "failed, 4 output could not be written\n";
  return out.str();
}

namespace {
// Text for troff: a leading dot or quote would start a request, and backslashes and hyphens are
// escaped (a plain '-' may be typeset as a hyphen, not the minus an option needs).
std::string troff_text(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '\\')
      out += "\\e";
    else if (c == '-')
      out += "\\-";
    else
      out += c;
  }
  if (!out.empty() && (out[0] == '.' || out[0] == '\'')) out = "\\&" + out;
  return out;
}
}  // namespace

std::string man_page() {
  std::ostringstream out;
  out << ".TH MESHPRO 1 \"\" \"meshpro\" \"User Commands\"\n"
         ".SH NAME\nmeshpro \\- read a mesh, apply operations in order, write the result\n"
         ".SH SYNOPSIS\n.B meshpro\n.I IN OUT\n[\\fB\\-op\\fR [\\fIparam\\fR ...]] ...\n"
         ".SH DESCRIPTION\n"
      << troff_text(
             "IN is a mesh (.off .ray .obj .ply .stl) or an image (.png .jpg .ppm) read as a height field; OUT is "
             ".off .ray .obj .ply (binary) .stl (binary), or - for OFF on standard output. The operations are "
             "applied in the order given. Parameters marked 'x radius' are multiplied by half the bounding-box "
             "diagonal of the working mesh. OUT is written to a temporary beside it and renamed into place, "
             "never left half-written.")
      << "\n.SH OPERATIONS\n";
  for (const Operation& op : operations()) {
    const std::string params = parameter_list(op);
    if (params.empty())
      out << ".TP\n.B \\-" << troff_text(op.name);
    else
      out << ".TP\n.BI \"\\-" << troff_text(op.name) << " \" \"" << troff_text(params) << "\"";
    out << "\n" << troff_text(op.help) << "\n";
  }
  out << ".SH FLAGS\n";
  for (const Flag& flag : flags()) out << ".TP\n.B " << troff_text(flag.name) << "\n" << troff_text(flag.help) << "\n";
  out << ".SH EXIT STATUS\n"
         ".TP\n0\nsuccess\n.TP\n1\nusage: an unknown operation, or a missing or malformed parameter\n"
         ".TP\n2\ninput: a file that cannot be read or is malformed\n"
         ".TP\n3\nan operation's precondition does not hold and it could not repair it\n"
         ".TP\n4\noutput: the file could not be written\n";
  return out.str();
}

std::string bash_completion() {
  std::string words;
  for (const Flag& flag : flags()) words += std::string(words.empty() ? "" : " ") + flag.name;
  for (const Operation& op : operations()) words += " -" + op.name;
  return "# bash completion for meshpro, written by `meshpro -help bash` from its registry of operations.\n"
         "_meshpro() {\n"
         "  local cur=${COMP_WORDS[COMP_CWORD]}\n"
         "  if [[ $cur == -* ]]; then\n"
         "    COMPREPLY=($(compgen -W \"" +
         words +
         "\" -- \"$cur\"))\n"
         "  else\n"
         "    COMPREPLY=($(compgen -f -- \"$cur\"))\n"
         "  fi\n"
         "}\n"
         "complete -o filenames -F _meshpro meshpro\n";
}

}  // namespace meshpro::cli
