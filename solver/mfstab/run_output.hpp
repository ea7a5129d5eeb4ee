// The files a run writes besides time_series.csv and summary.json: one VTK XML frame per output
// step, particles_NNNNNN.vtu (displacement, velocity and, with nodal integration, the particles'
// F, det F, Cauchy stress, energy density and reference volume) and, with stress points,
// stress_points_NNNNNN.vtu (the same fields at the stress points' current positions, eq. 2), each
// listed with its time in particles.pvd and stress_points.pvd for ParaView.
#pragma once

#include "mfstab/leapfrog.hpp"
#include "mfstab/particle_system.hpp"

#include <string>
#include <utility>
#include <vector>

namespace mfstab {

/// (time s, file name) of each frame written so far.
using FrameSeries = std::vector<std::pair<double, std::string>>;

/// Writes frame `frame` of state s into dir and appends it to the series and their .pvd files;
/// `binary`: inline base64 arrays (exact) instead of ASCII.
template <int dim>
void write_vtk_frame(const std::string& dir, long frame, const LeapfrogState& s,
                     const ParticleSystem<dim>& sys, FrameSeries& particle_series,
                     FrameSeries& stress_series, bool binary);

/// A frame series as text ("t file" per line, t to 17 digits) for a checkpoint, and back.
std::string join_series(const FrameSeries& s);
FrameSeries split_series(const std::string& text);

} // namespace mfstab
