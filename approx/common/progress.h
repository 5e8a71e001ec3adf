#pragma once
// Progress of a long operation, shown on standard error only when it is a terminal: one line
// rewritten in place at most five times a second, and erased when the operation ends, so logs and
// pipes never see it.
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>

namespace meshpro {

class Progress {
 public:
  explicit Progress(std::string label);  // e.g. "-union: voxelizing the working mesh"
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // fraction in [0, 1]; safe to call from several threads at once.
  void update(double fraction);

  // A second display of every progress (the viewer's status line), called on each update and with
  // fraction -1 when the operation ends; nullptr for none. Set it before starting operations.
  using Observer = void (*)(const std::string& label, double fraction);
  static void set_observer(Observer observer);

 private:
  std::string label_;
  bool shown_ = false;  // whether standard error is a terminal
  bool drawn_ = false;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace meshpro
