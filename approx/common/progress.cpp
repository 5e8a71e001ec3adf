#include "approx/common/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace meshpro {

namespace {
std::atomic<Progress::Observer> observer{nullptr};
}

void Progress::set_observer(Observer o) { observer = o; }

Progress::Progress(std::string label)
    : label_(std::move(label)), shown_(::isatty(STDERR_FILENO) == 1), last_(std::chrono::steady_clock::now()) {}

Progress::~Progress() {
  if (const Observer o = observer) o(label_, -1);
  if (drawn_) std::fprintf(stderr, "\r%*s\r", static_cast<int>(label_.size() + 16), "");
}

void Progress::update(double fraction) {
  if (const Observer o = observer) o(label_, std::clamp(fraction, 0.0, 1.0));
  if (!shown_) return;
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return;  // another thread is drawing; one line is enough
  const auto now = std::chrono::steady_clock::now();
  // Operations shorter than half a second never draw; after that, five updates a second.
  if (now - last_ < std::chrono::milliseconds(drawn_ ? 200 : 500)) return;
  last_ = now;
  drawn_ = true;
  const int percent = static_cast<int>(100 * std::clamp(fraction, 0.0, 1.0));
  std::fprintf(stderr, "\rmeshpro: %s %3d%%", label_.c_str(), percent);
  std::fflush(stderr);
}

}  // namespace meshpro
