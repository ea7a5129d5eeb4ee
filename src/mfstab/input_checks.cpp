#include "mfstab/input_checks.hpp"

#include <atomic>
#include <cmath>
#include <fstream>
#include <sstream>

namespace mfstab {

double require_finite(double v, const std::string& name) {
  if (!std::isfinite(v)) throw InvalidInput(name + " = " + num(v) + ": must be a finite number");
  return v;
}

double require_in(double v, double lo, double hi, const std::string& name) {
  if (!(std::isfinite(v) && v >= lo && v <= hi))
    throw InvalidInput(name + " = " + num(v) + ": allowed " + num(lo) + " to " + num(hi));
  return v;
}

double require_stretch(double v, const std::string& name) {
  if (!(std::isfinite(v) && v > 0.0 && v <= max_stretch))
    throw InvalidInput(name + " = " + num(v) + ": a stretch must be finite, in (0, " +
                       num(max_stretch) + "]");
  return v;
}

double require_shear(double v, const std::string& name) {
  if (!(std::isfinite(v) && std::abs(v) <= max_stretch))
    throw InvalidInput(name + " = " + num(v) + ": a shear must be finite, in [-" +
                       num(max_stretch) + ", " + num(max_stretch) + "]");
  return v;
}

std::uint64_t machine_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::string key;
    std::uint64_t kb = 0;
    if (f >> key >> kb && key == "MemTotal:") return kb * 1024;
  }
  return 0;
}

namespace {
std::atomic<double> memory_budget{0.0}; // bytes; 0: none
} // namespace

void set_memory_budget(double bytes) {
  if (!(std::isfinite(bytes) && bytes >= 0.0))
    throw InvalidInput("--max-memory = " + num(bytes / 1e9) + " GB: must be a finite number >= 0");
  memory_budget.store(bytes);
}

void require_memory(double bytes, const std::string& what) {
  const double cap = memory_budget.load();
  if (cap > 0.0 && !(bytes <= cap))
    throw InvalidInput(what + ": the model needs about " + num(bytes / 1e9) +
                       " GB, more than the budget --max-memory = " + num(cap / 1e9) + " GB");
  const double total = static_cast<double>(machine_memory_bytes());
  if (total > 0.0 && !(bytes <= total))
    throw InvalidInput(what + ": the model needs about " + num(bytes / 1e9) +
                       " GB, more than this machine's memory (" + num(total / 1e9) + " GB)");
}

} // namespace mfstab
