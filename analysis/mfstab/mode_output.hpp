// Writing the lowest modes of a finite 2D model (finite_body.hpp): modes.csv, one row per mode
// (omega^2 in rad^2/s^2, its real part over omega0^2, the kind), and mode_NNN.vtu for ParaView,
// the particles at their analysed positions with the mode shape's real and imaginary parts.
#pragma once

#include "mfstab/finite_body.hpp"

#include <string>

namespace mfstab {

/// Creates dir and writes dir/modes.csv and dir/mode_NNN.vtu (atomically).
void write_modes(const std::string& dir, const ModesResult<2>& r, const Configuration<2>& c);

} // namespace mfstab
