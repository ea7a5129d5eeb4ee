#include "mfstab/audit_keys.hpp"

#include "mfstab/types.hpp"

#include <cmath>
#include <cstdlib>

namespace mfstab {

AuditKeys read_audit_keys(Scene& scene) {
  AuditKeys k;
  k.every = scene.integer("audit.every", 0, 0, 1000000000L);
  k.lambda1 = scene.text("audit.lambda1", "");
  k.lambda2 = scene.text("audit.lambda2", "");
  k.lambda3 = scene.text("audit.lambda3", "");
  // states: "[[F11, F12, F21, F22], ...]", a string holding the rows of F
  const std::string text = scene.text("audit.states", "");
  if (!text.empty()) {
    std::vector<double> row;
    int depth = 0;
    std::string number;
    auto flush = [&] {
      if (number.empty()) return;
      char* end = nullptr;
      const double v = std::strtod(number.c_str(), &end);
      if (*end || !std::isfinite(v))
        throw InvalidInput("audit.states: '" + number + "' is not a finite number");
      row.push_back(v);
      number.clear();
    };
    for (char c : text) {
      if (c == '[') {
        ++depth;
      } else if (c == ']') {
        flush();
        if (depth == 2) k.states.push_back(row), row.clear();
        --depth;
      } else if (c == ',' || c == ' ') {
        flush();
      } else {
        number += c;
      }
    }
    if (k.states.empty())
      throw InvalidInput("audit.states = '" + text +
                         "': expected [[F11, F12, F21, F22], ...] (row-major, dim x dim each)");
  }
  return k;
}

/// Throws InvalidInput when the scene file (with the recorded overrides) no longer gives the

} // namespace mfstab
