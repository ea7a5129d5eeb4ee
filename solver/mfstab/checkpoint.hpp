// Checkpoints of a run: everything needed to continue bit for bit (integrator state, accumulated
// work, recorded series), in a small binary file written atomically. A checkpoint carries a
// fingerprint of the scene; a checkpoint of another scene is refused.
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace mfstab {

struct Checkpoint {
  std::string fingerprint;
  long step = 0;
  double t = 0.0, dt = 0.0;
  Eigen::VectorXd x, v, a;
  std::vector<double> scalars;             // run-specific accumulators
  std::vector<std::vector<double>> series; // run-specific recorded series
  std::vector<std::string> texts;          // run-specific text (CSV rows, file lists)
  std::vector<double> history;             // committed quadrature-point history (version 03)
};

void save_checkpoint(const std::string& path, const Checkpoint& c);
/// Format version 03 (02 and the history) ends in an FNV-1a checksum of its contents; versions 02
/// (no history) and 01 (no checksum) are read.
/// Throws InvalidInput naming the file and byte offset if it is not a checkpoint of this format,
/// or its checksum does not match
/// (a size announced beyond the end of the file is refused before anything is allocated).
Checkpoint load_checkpoint(const std::string& path);

} // namespace mfstab
