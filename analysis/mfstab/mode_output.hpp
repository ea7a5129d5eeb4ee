// Writing the lowest modes of a finite 2D model (finite_body.hpp): modes.csv, one row per mode
// (omega^2 in rad^2/s^2, its real part over omega0^2, the kind), and mode_NNN.vtu for ParaView,
// the particles at their analysed positions with the mode shape's real and imaginary parts, the
// mesh's triangles when given (ParaView draws the deformed surface: Warp By Vector on mode_real),
// omega^2 as FieldData; modes.pvd lists the modes as "time steps" 0, 1, 2, ... to step through.
#pragma once

#include "mfstab/finite_body.hpp"
#include "mfstab/io/vtk_writer.hpp"

#include <string>

namespace mfstab {

/// Creates dir and writes dir/modes.csv, dir/mode_NNN.vtu and dir/modes.pvd (atomically); `cells`
/// are the model's cells (a mesh's triangles; empty: vertices).
void write_modes(const std::string& dir, const ModesResult<2>& r, const Configuration<2>& c,
                 const VtkCells& cells = {});

} // namespace mfstab
