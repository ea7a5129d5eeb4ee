// The HTML page of mfstab report: one file, the data embedded as JSON, plain inline JavaScript
// drawing SVG (no library, no network).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace mfstab::cli {

/// The page for `data`: title, axes, lambda1 and lambda2 (the grid values), states (per row of the
/// map: verdict, growth rate 1/s, k1, k2 rad/m, min normalised, min omega^2), branches (by state
/// index: s, re1, re2, im1, im2, growth), ticks, boundary and exact_boundary (segments
/// [a1, a2, b1, b2]), discretisation, material, source.
std::string report_page(const nlohmann::json& data);

} // namespace mfstab::cli
