#include "viewer/session.h"

#include <chrono>
#include <iomanip>
#include <iostream>

#include "approx/common/errors.h"
#include "approx/common/progress.h"
#include "approx/io/mesh_io.h"
#include "cli/pipeline.h"

namespace meshpro::viewer {

namespace {
// The one operation running at a time reports its progress here (Progress::Observer is a plain
// function, so the state it fills is global).
std::mutex progress_mutex;
std::string progress_label_now;
std::atomic<double> progress_fraction_now{-1};

void observe_progress(const std::string& label, double fraction) {
  std::lock_guard<std::mutex> lock(progress_mutex);
  progress_label_now = fraction < 0 ? std::string() : label;
  progress_fraction_now = fraction;
}

// Generations are unique across sessions, so a renderer that drew another session's mesh never
// mistakes it for this one's.
std::atomic<uint64_t> next_generation{1};

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

struct Session::Result {
  std::atomic<bool> done{false};
  cli::Context context;
  std::string error;
  std::ostringstream report;
  bool changes_mesh = true;
};

Session::Session(Mesh mesh, bool verbose) : generation_(next_generation++) {
  context_.mesh = std::move(mesh);
  context_.verbose = verbose;
  Progress::set_observer(observe_progress);
}

Session::~Session() { wait(); }

std::string Session::start(const cli::Operation& op, const std::vector<std::string>& words) {
  if (running()) return "error: -" + running_name_ + " is still running";
  cli::Step step;
  try {
    step = cli::parse_step(op, words);
  } catch (const Error& e) {
    return std::string("error: ") + e.what();
  }
  auto result = std::make_shared<Result>();
  result->context = context_;
  result->context.report = &result->report;
  result->context.log = context_.verbose ? &std::cerr : nullptr;
  result->changes_mesh = op.changes_mesh;
  result_ = result;
  running_name_ = op.name;
  started_ = now_seconds();
  progress_fraction_now = -1;
  worker_ = std::thread([result, step]() mutable {
    try {
      cli::load_file_arguments(step);
      cli::run_steps(result->context, {step});
    } catch (const Error& e) {
      result->error = e.what();
    } catch (const std::bad_alloc&) {
      result->error = "out of memory";
    } catch (const std::exception& e) {
      result->error = e.what();
    }
    result->done = true;
  });
  return "";
}

void Session::wait() {
  if (worker_.joinable()) worker_.join();
}

std::string Session::poll() {
  if (!result_ || !result_->done) return "";
  wait();
  const std::shared_ptr<Result> result = std::move(result_);
  const double seconds = now_seconds() - started_;
  const std::string name = "-" + running_name_;
  running_name_.clear();
  if (!result->error.empty()) return "error: " + result->error;
  reports_ += result->report.str();
  std::ostringstream line;
  line << name << ": " << std::fixed << std::setprecision(2) << seconds << " s";
  if (result->changes_mesh) {
    undo_.push_back(std::move(context_.mesh));
    generation_ = next_generation++;
    line << " -> " << cli::mesh_counts(result->context.mesh);
  }
  // Settings (-seed, -boolean, -voxelsize) live in the context too, so it is taken whole.
  context_ = std::move(result->context);
  context_.report = nullptr;
  context_.log = nullptr;
  return line.str();
}

std::string Session::running_operation() const { return running_name_; }

std::string Session::progress_label() const {
  std::lock_guard<std::mutex> lock(progress_mutex);
  return progress_label_now;
}

double Session::progress_fraction() const { return progress_fraction_now; }

double Session::running_seconds() const { return running() ? now_seconds() - started_ : 0; }

bool Session::undo() {
  if (running() || undo_.empty()) return false;
  context_.mesh = std::move(undo_.back());
  undo_.pop_back();
  generation_ = next_generation++;
  return true;
}

void Session::save(const std::string& path) const { write_mesh(context_.mesh, path, context_.output_notation); }

}  // namespace meshpro::viewer
