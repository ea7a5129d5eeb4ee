// Figures of the molecular chain (paper example 4.2, issue 13): the initial wave (Figure 7), the
// displacement snapshots of the coupled models against the full MD chain (Figure 8), the energy
// history by region, and the reflection spectrum R(k). Each writes <stem>.png, <stem>.svg and
// <stem>.gp from CSV data written beforehand (columns named in each function).
#pragma once

#include <string>
#include <vector>

namespace mfstab::figures {

/// Figure 7: csv columns X_r0, u_sigma.
void plot_chain_wave(const std::string& csv, const std::string& title,
                     const std::string& output_stem);

struct SnapshotPanel {
  std::string title, coupled_csv, reference_csv;   // columns X_r0, u_sigma, part
  double overlap_start = 0.0, molecular_end = 0.0; // r0, shaded
};
/// Figure 8: one panel per entry, coupled atoms and continuum against the full MD chain.
void plot_chain_snapshots(const std::vector<SnapshotPanel>& panels, const std::string& output_stem);

struct EnergyPanel {
  std::string title, csv; // columns t_tau, molecular, overlap, continuum, total (over E0)
};
/// Energy history: one panel per model.
void plot_chain_energy(const std::vector<EnergyPanel>& panels, const std::string& output_stem);

/// R(k): csv columns k_r0, then one column per series (named in `series`), log y.
void plot_reflection_spectrum(const std::string& csv, const std::vector<std::string>& series,
                              double cutoff_k_r0, const std::string& title,
                              const std::string& output_stem);

} // namespace mfstab::figures
