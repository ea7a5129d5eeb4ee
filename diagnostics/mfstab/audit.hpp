// The stability audit: the run's own states through the run's own discretisation.
//
// Every quadrature point of a run carries its deformation gradient F_q in every output frame. The
// audit analyses the homogeneous state F_q of each point with the discretisation the run used
// (kernel, gradient, quadrature, arrangement, weight, support, material): the plane-wave verdict
// over the whole Brillouin zone of the run's lattice (stability.hpp), and the material's own
// verdict (loss of strong ellipticity, exact_state). A point is a method-only instability when the
// discretisation is unstable there while the material is not: the failure the user can fix by
// choosing another discretisation.
//
// Clustering: the entries of F are rounded to multiples of `tolerance` and every point of a cluster
// takes the verdict of the cluster's centre (the rounded F), so each distinct state is analysed
// once, the result does not depend on the order of the points, and the centre is a cache key: a
// point's F differs from its centre by at most tolerance/2 in each entry. A cache on disk keyed by
// (discretisation, material, analysis options, tolerance) and the centre makes a repeated audit
// cost nothing.
//
// The local state is that of an infinite lattice of the run's arrangement at F_q: near a boundary,
// a crack or a strong gradient it is a model of the point, not the point itself (as in the paper's
// own analysis). A mesh scene is analysed on the lattice of its arrangement.
//
// Where it lives: the states' analysis and clustering in state_auditor.hpp (its cache in
// audit_cache.cpp), one frame's in audit_frames.hpp; reading a run in audit_reading.hpp, writing
// the audit's files in audit_report.hpp; the in-run audit in in_run_audit.hpp.
//
//   const RunAudit a = audit_run("out/plate_pull", all_scene_kinds(), AuditOptions{});
//   bool bad = a.failed(FailOn::unstable);
#pragma once

#include "mfstab/audit_frames.hpp"
#include "mfstab/scene_kind.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace mfstab {

/// What audit_run returns: audit.json's contents and the samples.
struct RunAudit {
  nlohmann::json report;
  std::vector<AuditSample> samples;
  int dim = 2;
  DiscretisationSpec spec;
  Material material;
  std::optional<J2Plasticity> j2;        // a J2 run: its constants
  std::vector<J2AuditedPoint> j2_points; // a J2 run: every cluster's representative state
  bool failed(FailOn f) const;           // some point of some frame fails the gate
  FailOn gate = FailOn::never;
};

/// Audits the run in `folder` (finished, faulted or interrupted): reads summary.json, rebuilds the
/// discretisation from the scene values it records, checks that the scene file (with the recorded
/// overrides) still gives those values, reads every frame carrying F (stress_points.pvd with
/// stress-point integration, particles.pvd with nodal integration), and writes into `folder`:
/// audit_NNNNNN.vtu + audit.pvd (per-point verdict, growth_rate, e_foldings_per_step,
/// critical_k, material_verdict, method_only, the legend in field data), audit.json and
/// audit_states.csv (one row per frame and cluster). A J2 run's frames (they carry each point's
/// C^p^-1 and eps_p, and the constants) are audited at each point's own plastic state
/// (j2_state_auditor.hpp). All files appear together or none. Throws
/// InvalidInput naming the file and the value for a folder that is not a run, a changed or
/// missing scene, frames of different point counts, or det F <= 0.
RunAudit audit_run(const std::string& folder, const SceneKinds& kinds, const AuditOptions& options);

/// The preflight: the initial state of every quadrature point of a scene, and the states the
/// scene's [audit] section declares (lambda1, lambda2 [, lambda3] as lo:hi:n ranges of the
/// principal stretches in the lattice axes; or states = [[F11, F12, ...], ...], row-major, dim x
/// dim each). Reads the [audit] keys from `scene` (so that the run accepts them). Returns one
/// sample per distinct state (frame -1: initial, -2: declared) and the report.
RunAudit preflight(Scene& scene, const SceneKinds& kinds, const AuditOptions& options);

} // namespace mfstab
