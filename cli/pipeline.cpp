#include "cli/pipeline.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <ostream>
#include <unordered_set>

#include "approx/common/errors.h"
#include "approx/io/mesh_io.h"
#include "cli/version.h"
#include "exact/exact_mesh.h"

namespace meshpro::cli {

namespace {
// Vertices that share their position with another vertex: the copies a solid touching itself keeps
// apart, which a format of positions alone (STL) cannot.
size_t coincident_vertices(const Mesh& mesh) {
  std::unordered_set<Vec3, Vec3Hash> seen;
  size_t coincident = 0;
  for (Index v = 0; v < mesh.num_vertices(); ++v)
    if (!mesh.is_isolated(v) && !seen.insert(mesh.position(v)).second) ++coincident;
  return coincident;
}

double parse_real(const std::string& op, const Param& p, const std::string& token) {
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  if (token.empty() || end != token.c_str() + token.size())
    throw UsageError("-" + op + ": parameter " + p.name + " must be a number, got '" + token + "'");
  if (!std::isfinite(v)) throw UsageError("-" + op + ": parameter " + p.name + " must be finite, got '" + token + "'");
  return v;
}

long long parse_int(const std::string& op, const Param& p, const std::string& token) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(token.c_str(), &end, 10);
  if (token.empty() || end != token.c_str() + token.size())
    throw UsageError("-" + op + ": parameter " + p.name + " must be an integer, got '" + token + "'");
  if (errno == ERANGE)
    throw UsageError("-" + op + ": parameter " + p.name + " is beyond the 64-bit integers, got '" + token + "'");
  return v;
}

void check_bound(const std::string& op, const Param& p, double v, const std::string& token) {
  const char* need = nullptr;
  switch (p.bound) {
    case Param::Bound::Any:
      return;
    case Param::Bound::NonNegative:
      need = v >= 0 ? nullptr : "0 or more";
      break;
    case Param::Bound::Positive:
      need = v > 0 ? nullptr : "positive";
      break;
    case Param::Bound::UnitInterval:
      need = v >= 0 && v <= 1 ? nullptr : "in [0, 1]";
      break;
    case Param::Bound::AtMostHalf:
      need = v >= 0 && v <= 0.5 ? nullptr : "in [0, 0.5]";
      break;
    case Param::Bound::PositiveAtMostHalf:
      need = v > 0 && v <= 0.5 ? nullptr : "in (0, 0.5]";
      break;
    case Param::Bound::Count:
      need = v >= 1 && v <= 1e6 ? nullptr : "from 1 to 1000000";
      break;
    case Param::Bound::NonZeroDirection:
      return;  // checked with the next two by check_direction
  }
  if (need) throw UsageError("-" + op + ": parameter " + p.name + " must be " + need + ", got '" + token + "'");
}

// A NonZeroDirection parameter and the two after it must not all be zero.
void check_direction(const Operation& op, const Arguments& args) {
  for (size_t k = 0; k + 2 < op.params.size(); ++k) {
    if (op.params[k].bound != Param::Bound::NonZeroDirection) continue;
    if (args[k].number == 0 && args[k + 1].number == 0 && args[k + 2].number == 0)
      throw UsageError("-" + op.name + ": (" + op.params[k].name + " " + op.params[k + 1].name + " " +
                       op.params[k + 2].name + ") is a direction and must not be zero");
  }
}

void check_choice(const std::string& op, const Param& p, const std::string& token) {
  std::string words;
  for (const std::string& choice : p.choices) {
    if (token == choice) return;
    words += (words.empty() ? "" : " | ") + choice;
  }
  throw UsageError("-" + op + ": parameter " + p.name + " must be one of " + words + ", got '" + token + "'");
}

std::string counts(const Context& c) {
  return c.exact_mesh ? mesh_counts(*c.exact_mesh) + " (exact)" : mesh_counts(c.mesh);
}

// Throws PreconditionError when an operation produced a NaN or infinite coordinate.
void check_finite(const Mesh& mesh, const std::string& op) {
  for (Index v = 0; v < mesh.num_vertices(); ++v)
    if (!is_finite(mesh.position(v)))
      throw PreconditionError("-" + op + " produced a non-finite coordinate at vertex " + std::to_string(v) +
                              " (the result would not be a valid mesh)");
}

}  // namespace

void run_operation(const Operation& op, Context& context, const Arguments& args) {
  try {
    op.run(context, args);
  } catch (const Error&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    // A library's exception (CGAL's, OpenVDB's, the standard library's) is a failed precondition of
    // this operation that the library noticed before we did: one line naming it, never an abort.
    throw PreconditionError("-" + op.name + " failed: " + one_line(e.what()));
  }
}

void check_output_path(const std::string& input, const std::string& output) {
  format_for_writing(output);
  if (output != "-") check_output_location(input, output);
}

void check_output_location(const std::string& input, const std::string& output) {
  struct stat in_stat, out_stat;
  if (::stat(output.c_str(), &out_stat) == 0) {
    if (S_ISDIR(out_stat.st_mode)) throw OutputError(output + ": is a directory");
    if (::stat(input.c_str(), &in_stat) == 0 && in_stat.st_dev == out_stat.st_dev && in_stat.st_ino == out_stat.st_ino)
      throw OutputError(output + ": is the input file; refusing to overwrite the input (write to another path)");
  }
  const size_t slash = output.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "." : (slash == 0 ? "/" : output.substr(0, slash));
  struct stat dir_stat;
  if (::stat(folder.c_str(), &dir_stat) != 0 || !S_ISDIR(dir_stat.st_mode))
    throw OutputError(output + ": the folder " + folder + " does not exist");
  if (::access(folder.c_str(), W_OK) != 0 && !(::stat(output.c_str(), &out_stat) == 0 && !S_ISREG(out_stat.st_mode)))
    throw OutputError(output + ": the folder " + folder + " is not writable");
}

Step parse_step(const Operation& op, const std::vector<std::string>& tokens) {
  Step step{&op, {}};
  for (size_t k = 0; k < op.params.size(); ++k) {
    const Param& p = op.params[k];
    if (k >= tokens.size())
      throw UsageError("-" + op.name + ": missing parameter " + p.name + " (usage: -" + op.name + " " +
                       parameter_list(op) + ")");
    Argument value;
    value.text = tokens[k];
    if (p.type == ParamType::Real) {
      value.number = parse_real(op.name, p, value.text);
      check_bound(op.name, p, value.number, value.text);
    } else if (p.type == ParamType::Int) {
      value.integer = parse_int(op.name, p, value.text);
      value.number = static_cast<double>(value.integer);
      check_bound(op.name, p, value.number, value.text);  // exact: a bound is 0 or 1
    } else if (p.type == ParamType::Choice)
      check_choice(op.name, p, value.text);
    step.args.push_back(std::move(value));
  }
  check_direction(op, step.args);
  return step;
}

Invocation parse_arguments(const std::vector<std::string>& args) {
  Invocation inv;
  std::vector<std::string> positional;
  for (size_t i = 0; i < args.size();) {
    const std::string& a = args[i++];
    if (a == "-help" || a == "--help" || a == "-h") {
      inv.help = true;
      using Format = Invocation::HelpFormat;
      const std::string next = i < args.size() ? args[i] : "";
      const Format format = next == "markdown" ? Format::Markdown
                            : next == "man"    ? Format::Man
                            : next == "bash"   ? Format::Bash
                                               : Format::Text;
      if (format != Format::Text) inv.help_format = format, ++i;
      continue;
    }
    if (a == "-v") {
      inv.verbose = true;
      continue;
    }
    if (is_version_flag(a)) {
      inv.version = true;
      continue;
    }
    if (a.size() > 1 && a[0] == '-') {
      const Operation* op = find_operation(std::string_view(a).substr(1));
      if (!op) throw UsageError("unknown operation '" + a + "' (meshpro -help lists them)");
      const size_t available = std::min(op->params.size(), args.size() - i);
      inv.steps.push_back(parse_step(*op, std::vector<std::string>(args.begin() + i, args.begin() + i + available)));
      i += available;
      continue;
    }
    positional.push_back(a);
  }
  if (inv.help || inv.version) return inv;
  if (positional.size() < 2)
    throw UsageError("expected IN and OUT mesh files (usage: meshpro IN OUT [-op [param ...]] ...; meshpro -help)");
  if (positional.size() > 2)
    throw UsageError("unexpected argument '" + positional[2] + "' (only IN and OUT are given without a leading '-')");
  inv.input = positional[0];
  inv.output = positional[1];
  return inv;
}

void load_file_arguments(Step& step) {
  for (size_t k = 0; k < step.op->params.size(); ++k)
    if (step.op->params[k].type == ParamType::File) {
      Argument& arg = step.args[k];
      arg.soup = std::make_shared<const PolygonSoup>(read_soup(arg.text));
      arg.mesh = std::make_shared<const Mesh>(build_file_mesh(*arg.soup, arg.text));
    }
}

void load_file_arguments(Invocation& inv) {
  for (Step& step : inv.steps) load_file_arguments(step);
}

void run_steps(Context& context, const std::vector<Step>& steps) {
  for (const Step& step : steps) {
    if (step.op->uses == Operation::Uses::Doubles) settle_exact_mesh(context);  // logs its own time
    const auto t0 = std::chrono::steady_clock::now();
    run_operation(*step.op, context, step.args);
    if (step.op->uses == Operation::Uses::Exact) context.exact_producer = step.op->name;
    if (step.op->changes_mesh) {
      context.mesh_is_input = false;
      context.input_soup.reset();
      if (!context.exact_mesh) check_finite(context.mesh, step.op->name);
    }
    log_line(context, step.op->name, elapsed_text(t0) + " -> " + counts(context));
  }
  settle_exact_mesh(context);
}

int run_meshpro(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  try {
    Invocation inv = parse_arguments(args);
    if (inv.help) {
      using Format = Invocation::HelpFormat;
      switch (inv.help_format) {
        case Format::Text:
          out << help_text();
          break;
        case Format::Markdown:
          out << markdown_table();
          break;
        case Format::Man:
          out << man_page();
          break;
        case Format::Bash:
          out << bash_completion();
          break;
      }
      return 0;
    }
    if (inv.version) {
      out << version_line("meshpro") << "\n";
      return 0;
    }
    check_output_path(inv.input, inv.output);
    Context context;
    context.verbose = inv.verbose;
    // With the mesh on standard output, reports must not mix into it.
    context.report = inv.output == "-" ? &err : &out;
    context.log = &err;
    log_line(context, "", version_line("meshpro"));
    auto t0 = std::chrono::steady_clock::now();
    {
      auto soup = std::make_shared<const PolygonSoup>(read_soup(inv.input));
      context.mesh = build_file_mesh(*soup, inv.input, &context.input_repairs);
      for (const std::string& note : soup->reading_notes) log_line(context, "", note, LogLevel::Warning);
      const BuildReport& r = context.input_repairs;
      if (r.dropped_duplicate_faces || r.split_nonmanifold_edges || r.split_nonmanifold_vertices ||
          r.cut_nonorientable_edges || r.flipped_faces || r.split_pinched_faces)
        context.input_soup = std::move(soup);
    }
    log_line(context, "", "read " + inv.input + ": " + elapsed_text(t0) + " -> " + mesh_counts(context.mesh));
    if (context.input_repairs.any_repair())
      log_line(context, "", inv.input + ": repaired: " + context.input_repairs.summary());
    if (const size_t kept = context.input_repairs.kept_coincident_vertices)
      log_line(context, "",
               inv.input + ": " + std::to_string(kept) +
                   " coincident vertices kept apart: the triangles are a closed manifold with them apart");
    load_file_arguments(inv);
    for (const Step& step : inv.steps)
      for (const Argument& arg : step.args)
        if (arg.soup)
          for (const std::string& note : arg.soup->reading_notes) log_line(context, "", note, LogLevel::Warning);
    run_steps(context, inv.steps);
    t0 = std::chrono::steady_clock::now();
    if (inv.output == "-") {
      const OutputBuffer text = format_off(context.mesh, context.output_notation);
      for (const std::string_view piece : text.pieces()) out << piece;
      out << std::flush;
      if (!out) throw OutputError("standard output: write failed");
    } else {
      if (format_for_writing(inv.output) == MeshFormat::Stl)
        if (const size_t copies = coincident_vertices(context.mesh))
          log_line(context, "",
                   inv.output + ": STL keeps positions only, so the " + std::to_string(copies) +
                       " vertex copies where the solid touches itself will be merged by a reader (OFF, OBJ "
                       "and PLY keep them apart)",
                   LogLevel::Warning);
      write_mesh(context.mesh, inv.output, context.output_notation);
    }
    log_line(context, "",
             "wrote " + (inv.output == "-" ? std::string("standard output") : inv.output) + ": " + elapsed_text(t0));
    return 0;
  } catch (const Error& e) {
    out.flush();
    err << "meshpro: error: " << e.what() << "\n";
    return e.exit_code();
  } catch (const std::bad_alloc&) {
    out.flush();
    err << "meshpro: error: out of memory\n";
    return static_cast<int>(ErrorKind::Precondition);
  } catch (const std::exception& e) {
    // Outside any operation (reading, writing): still one line and an exit code, never an abort.
    out.flush();
    err << "meshpro: error: " << one_line(e.what()) << "\n";
    return static_cast<int>(ErrorKind::Precondition);
  }
}

}  // namespace meshpro::cli
