#pragma once
// The viewer's working mesh: registry operations run on it in the background, one at a time,
// with undo. No OpenGL here.
#include <atomic>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/registry.h"

namespace meshpro::viewer {

class Session {
 public:
  explicit Session(Mesh mesh, bool verbose = false);
  ~Session();  // waits for a running operation
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  const Mesh& mesh() const { return context_.mesh; }
  // New on every change of the mesh (an operation's result, undo), and unique across sessions,
  // so views know when to rebuild.
  uint64_t generation() const { return generation_; }

  // Parses the words as meshpro would (same checks and messages) and starts the operation on a
  // copy of the working mesh. Returns "" when it started, else the one-line error (usage, or
  // another operation still running).
  std::string start(const cli::Operation& op, const std::vector<std::string>& words);
  bool running() const { return worker_.joinable(); }
  // Takes a finished operation's result: the new mesh (the old one goes on the undo stack) or
  // its error. Returns the line to show ("-smooth: 0.12 s -> ...", "error: ..."), "" while it
  // still runs or when nothing ran. Call once per frame.
  std::string poll();
  void wait();  // blocks until the running operation finishes (then poll() takes it)

  // The running operation's name, its progress label and fraction (-1 when it reports none).
  std::string running_operation() const;
  std::string progress_label() const;
  double progress_fraction() const;
  double running_seconds() const;

  bool undo();  // false when there is nothing to undo
  size_t undo_depth() const { return undo_.size(); }
  void save(const std::string& path) const;  // throws OutputError, like meshpro's output
  // What -info and similar reports printed, most recent last.
  const std::string& reports() const { return reports_; }

 private:
  struct Result;
  cli::Context context_;
  std::vector<Mesh> undo_;
  uint64_t generation_;
  std::string reports_;
  std::thread worker_;
  std::shared_ptr<Result> result_;
  std::string running_name_;
  double started_ = 0;
};

}  // namespace meshpro::viewer
