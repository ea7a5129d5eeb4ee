#include "progress.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <unistd.h>

namespace mfstab::cli {

Progress::Progress(std::string what, long total)
    : what_(std::move(what)), total_(total),
      shown_(::isatty(2) != 0 && std::getenv("MFSTAB_NO_PROGRESS") == nullptr) {}

Progress::~Progress() {
  finish();
}

void Progress::tick(long n) {
  const long done = done_.fetch_add(n) + n;
  if (!shown_) return;
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return; // another thread is drawing
  const auto now = std::chrono::steady_clock::now();
  if (done < total_.load() && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  draw(done);
}

void Progress::retotal(std::string what, long total) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (shown_ && !finished_) std::fprintf(stderr, "\n");
  what_ = std::move(what);
  total_ = total;
  done_ = 0;
}

void Progress::draw(long done) {
  const long total = total_.load();
  if (total > 0 && done > total) { // past the announced work: a count of the rest
    std::fprintf(stderr, "\r%s [%s] 100%% + %ld more (boundary)", what_.c_str(),
                 std::string(30, '#').c_str(), done - total);
  } else if (total > 0) {
    const double f = std::min(1.0, double(done) / double(total));
    const int width = 30, filled = static_cast<int>(f * width + 0.5);
    std::fprintf(stderr, "\r%s [%s%s] %3d%% (%ld/%ld)", what_.c_str(),
                 std::string(filled, '#').c_str(), std::string(width - filled, ' ').c_str(),
                 static_cast<int>(100 * f + 0.5), done, total);
  } else {
    std::fprintf(stderr, "\r%s: %ld", what_.c_str(), done);
  }
  std::fflush(stderr);
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (!shown_) return;
  draw(done_.load());
  std::fprintf(stderr, "\n");
}

} // namespace mfstab::cli
