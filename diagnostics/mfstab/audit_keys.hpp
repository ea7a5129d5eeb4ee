// The [audit] section of a scene: the in-run audit's period (every = N output frames, 0: off) and
// the states the preflight analyses besides the scene's initial ones: ranges of the principal
// stretches in the lattice axes (lambda1, lambda2, lambda3 as lo:hi:n), or a list of F (states =
// "[[F11, F12, ...], ...]", row-major, dim x dim each).
#pragma once

#include "mfstab/scene.hpp"

#include <string>
#include <vector>

namespace mfstab {

struct AuditKeys {
  long every = 0;
  std::string lambda1, lambda2, lambda3;
  std::vector<std::vector<double>> states;
};

/// Reads the keys (so that the scene accepts them); throws InvalidInput naming audit.states for a
/// list that is not one of numbers.
AuditKeys read_audit_keys(Scene& scene);

} // namespace mfstab
