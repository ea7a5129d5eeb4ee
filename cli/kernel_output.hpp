// What `mfstab kernel` prints and writes: the text report and its JSON form (kernel_report.hpp).
#pragma once

#include "mfstab/kernel_report.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace mfstab::cli {

/// The report for a reader: the convention, the normalisation check, Swegle's sign of W'' and the
/// verdicts, the minimum of the Fourier transform.
std::string kernel_report_text(const KernelReport& report);

/// The same numbers, named with their units (lengths in m, k in 1/h, 1/dx and 1/R0).
nlohmann::json kernel_report_json(const KernelReport& report);

} // namespace mfstab::cli
