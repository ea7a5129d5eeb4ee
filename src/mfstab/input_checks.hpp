// Checks of numbers where they enter (command line, scene files, sidecars, meshes, checkpoints):
// finite and in range, integers without truncation, and a model-size budget against the
// machine's memory. Each check throws InvalidInput naming the key, the value and what is allowed.
//
//   const double l = require_stretch(text_value, "--lambda1");       // finite, in (0, 100]
//   require_memory(cells * 2048.0, "bar.cells = " + std::to_string(cells));
#pragma once

#include "mfstab/types.hpp"

#include <cstdint>
#include <string>

namespace mfstab {

/// The largest stretch (and |shear|) accepted for a deformation gradient: beyond it the
/// material laws overflow long before any discretisation question is asked.
inline constexpr double max_stretch = 100.0;

/// v if finite, else InvalidInput "name = v: must be a finite number".
double require_finite(double v, const std::string& name);
/// v if finite and lo <= v <= hi, else InvalidInput naming the interval.
double require_in(double v, double lo, double hi, const std::string& name);
/// A stretch: finite, in (0, max_stretch].
double require_stretch(double v, const std::string& name);
/// A shear (an off-diagonal of F): finite, |v| <= max_stretch.
double require_shear(double v, const std::string& name);

/// The machine's memory (MemTotal of /proc/meminfo), in bytes; 0 if unknown.
std::uint64_t machine_memory_bytes();
/// Throws InvalidInput "what: the model needs about X GB, more than this machine's memory (Y GB)"
/// if `bytes` exceeds the machine's memory, or the budget set by set_memory_budget; does nothing
/// if neither is known.
void require_memory(double bytes, const std::string& what);

/// Caps the model-size budget (bytes, process-wide; `--max-memory` of the program): models
/// estimated above it are refused like models beyond the machine's memory. 0 removes the cap.
/// Throws InvalidInput for a negative or non-finite value.
void set_memory_budget(double bytes);

} // namespace mfstab
