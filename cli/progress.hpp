// A progress bar on stderr for the long commands, drawn only when stderr is a terminal (silent in
// pipes, files and tests). tick() may be called from several threads at once.
//
//   Progress bar("map", states);   // "map [#######       ] 35% (910/2601)"
//   ... bar.tick(); ...            // once per unit of work
//   bar.finish();                  // the line is ended
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>
#include <string>

namespace mfstab::cli {

class Progress {
public:
  /// total <= 0: a count without a bar. Shown = stderr is a terminal and MFSTAB_NO_PROGRESS unset.
  Progress(std::string what, long total);
  ~Progress();
  void tick(long n = 1);
  /// More work than announced (e.g. a map's boundary bisection after its grid): a new total.
  void retotal(std::string what, long total);
  void finish();
  bool shown() const { return shown_; }

private:
  std::string what_;
  std::atomic<long> total_, done_{0};
  bool shown_, finished_ = false;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_{};
  void draw(long done);
};

} // namespace mfstab::cli
