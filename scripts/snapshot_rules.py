"""What a behaviour snapshot (scripts/snapshot_outputs.sh) holds that is provenance or a timing, by
name: the tables scripts/compare_snapshots.py leaves out of its comparison. Every entry was found
in two snapshots of one build (they differ in nothing else); a new key, column or line is a
difference until it is added here, with where it occurs.
"""
import re

# JSON keys removed before comparing (at any depth), with where they occur.
PROVENANCE_KEYS = {
    "version",  # program version: every sidecar (cli/output.cpp provenance), summary.json
    "git_revision",  # the build's git revision: every sidecar, summary.json
    "created_utc",  # when the file was written: every sidecar, summary.json, the report's data
}
TIMING_KEYS = {
    # seconds of one computation
    "seconds",  # map/exact/point sidecars (a number); modes.json (an object: total, assembly,
    # factorisation, eigensolver); nanoplate.json meshfree[]
    "seconds_total",  # lattice-map three_domains.json
    "seconds_method", "seconds_exact",  # figure1 summary panels
    "probe_seconds",  # nanoplate.json meshfree[]
    "lammps_seconds",  # nanoplate.json, nanoplate-mm mm.json
    "integration_seconds",  # summary.json of chain scenes (result)
    "analysis_s", "cost_measurement_s",  # advice.json
    "wall_s",  # charts: pareto_boundary.json references
    "cpu_s",  # charts: pareto_*.json cheapest_reaching_target
    "tile_seconds",  # merge sidecar: each tile's seconds (its "seconds" is their sum)
    # summary.json "timing" and audit.json "timing" objects (and taylor-bar runs.json)
    "wall_s_this_session", "integration_s", "output_s", "particle_steps_per_s", "run_wall_s",
    "read_s", "cache_s", "write_s", "total_s",
    # ratios of timings
    "speed_up",  # nanoplate.json meshfree[]: LAMMPS seconds over meshfree seconds
    "full_over_bridging", "full_over_handshake",  # bridging data/speed.json
    # chosen by measured CPU time (the cheapest configuration reaching a target error)
    "cheapest_reaching_target",  # charts: pareto_*.json
}

# Rows of paper_numbers.json (and paper_table.md.json) whose "ours" is a timing: their "quantity"
# starts with one of these. The row is kept, its "ours" removed.
TIMING_QUANTITIES = [
    "molecular mechanics time, side by side",  # nanoplate: LAMMPS seconds
    "meshfree time, ",  # nanoplate: meshfree seconds per particle count
    "speed-up MM / meshfree, ",  # nanoplate: their ratio
    "Taylor bar particle-steps per second",  # taylor-bar
]

# CSV columns removed before comparing: {file name pattern (fnmatch on the path relative to the
# snapshot, or on the file name): [column names]}.
TIMING_COLUMNS = {
    "pareto_boundary.csv": ["wall_s", "cpu_s"],  # charts: every configuration
    "pareto_solver.csv": ["wall_s", "cpu_s"],
    "speed_accuracy.csv": ["wall_s", "particle_steps_per_s"],  # taylor-bar
    "convergence.csv": ["seconds"],  # nanoplate: meshfree seconds per particle count
}

# The columns that name a row of those CSV files (the configuration it measures): publishing keeps
# the committed timing of a row found by these, also when its results changed (timings change
# only with --update-reference). A file without them names its rows by every non-timing column.
ROW_IDENTITY = {
    "pareto_boundary.csv": ["kernel", "grid", "k_samples", "tolerance"],
    "pareto_solver.csv": ["case", "width_h", "integration", "support"],
    "speed_accuracy.csv": ["tag"],
    "convergence.csv": ["crack_rule", "particles"],
}

# Text lines: (file name pattern, regular expression, what it is). The groups of each match (the
# timings, or the version) are replaced by <T> before the lines are compared.
N = r"([-+0-9.eE]+|nan|inf)"  # one printed number
MASKED_LINES = [
    ("help/*.stdout", r"^mfstab ([0-9][^ ]*) \(([0-9a-f]+|unknown)\)$",
     "provenance: mfstab --version (version, git revision)"),
    ("*.stdout", rf"^map: \d+ states in {N} s: ", "map"),
    ("*.stdout", rf"^map tile \d+/\d+: lambda2 rows \d+ to \d+, \d+ states in {N} s; ",
     "map --tile"),
    ("*.stdout", rf"^analysed in {N} s \(\d+ wave vectors sampled\)$", "point --dimension 3"),
    ("*.stdout", rf"^run: \d+ steps to t = \S+ s; {N} particle-steps/s; wall {N} s "
                 rf"\(integration {N} s, output {N} s\)", "run"),
    ("*.stdout", rf"^chain \(\w+\): \d+ steps in {N} s; ", "run of a chain scene"),
    ("*.stdout", rf"^nanoplate: \d+ particles, \d+ stress points, quasi-static in {N} s; ",
     "run of the nanoplate scene"),
    ("*.stdout", rf"^time: analysis {N} s, total {N} s \(the run took {N} s\)$", "audit"),
    ("*.stdout", rf"^modes: \d+ free unknowns, \d+ modes in {N} s \(assembly {N} s, "
                 rf"factorisation {N} s, eigensolver {N} s\)$", "modes"),
    ("*.stdout", rf"^figure1\([ab]\) \w+: \d+ x \d+ states in {N} s \(exact {N} s\); ", "figure1"),
    ("*.stdout", rf"^wrote figures/figure1a\.png, .* in {N} s$", "figure1"),
    ("*.stdout", rf"^(?:meshfree \w+|phonons): .* in {N} s; ", "lattice-map"),
    ("*.stdout", rf"^wrote nanoscale/three_domains\.png, \.svg, \.json in {N} s$", "lattice-map"),
    ("*.stdout", rf"^states analysed: .* in {N} s; costs: \d+ measured, \d+ from this machine's "
                 rf"cache, {N} s ", "advise"),
    ("*.stdout", rf"^\d+ steps of dt = \S+ tau: full MD \(\d+ atoms\) {N} s, bridging \(.*\) "
                 rf"{N} s, handshake {N} s; full / bridging = {N}, full / handshake = {N}$",
     "bridging speed"),
    ("*.stdout", r"^pareto_\w+: \d+ configurations; cheapest reaching \S+: (.*)$",
     "charts: the cheapest configuration by measured CPU time"),
    ("nanoplate/*.stdout", rf"(?:: LAMMPS|, diffraction|, visibility) {N} s(?: \(x{N}\))?",
     "nanoplate: LAMMPS and meshfree seconds, their ratio"),
    ("*.stdout", rf"^nanoplate-mm: .*: LAMMPS {N} s; ", "nanoplate-mm"),
    ("*.stderr", rf"^mfstab: \w+: (?:finished|fault|\w+), .*, {N} s$", "taylor-bar, per run"),
    ("*.stdout", r"^\| [^|]* \| (?:" + "|".join(re.escape(q) for q in TIMING_QUANTITIES) +
     r")[^|]* \| [^|]* \| [^|]* \| ([^|]*) \|", "paper-table: the ours cell of a timing row"),
    ("*.md", r"^\| [^|]* \| (?:" + "|".join(re.escape(q) for q in TIMING_QUANTITIES) +
     r")[^|]* \| [^|]* \| [^|]* \| ([^|]*) \|", "paper-table: the ours cell of a timing row"),
    # LAMMPS' own log (nanoplate, nanoplate-mm work folders)
    ("log.lammps", rf"^\s*read_data CPU = {N} seconds$", "LAMMPS"),
    ("log.lammps", rf"^Loop time of {N} on \d+ procs", "LAMMPS"),
    ("log.lammps", rf"^{N}% CPU use with ", "LAMMPS"),
    ("log.lammps", r"^(?:Pair|Bond|Kspace|Neigh|Comm|Output|Modify|Other)\s*\|(.*)$",
     "LAMMPS timing breakdown"),
    ("log.lammps", r"^Total wall time: (\S+)$", "LAMMPS"),
    ("log.lammps", r"^Performance: (.*)$", "LAMMPS"),
]

# HTML files embedding a JSON document (<script type="application/json" ...>): the document is
# compared as JSON (the keys above removed), the rest of the page as text.
EMBEDDED_JSON = re.compile(r'(<script type="application/json"[^>]*>)(.*?)(</script>)', re.S)

# Files compared for presence only: (pattern, why).
TIMING_FILES = [
    ("*/pareto_boundary.png", "charts: boundary error against measured CPU time"),
    ("*/pareto_boundary.svg", "charts: boundary error against measured CPU time"),
    ("*/pareto_solver.png", "charts: solver error against measured CPU time"),
    ("*/pareto_solver.svg", "charts: solver error against measured CPU time"),
    ("*/pareto_boundary_front.csv", "charts: the Pareto front in measured CPU time"),
    ("*/pareto_solver_front.csv", "charts: the Pareto front in measured CPU time"),
    ("*/speed_accuracy.png", "taylor-bar: error against measured wall time"),
    ("*/speed_accuracy.svg", "taylor-bar: error against measured wall time"),
    ("advise_costs/01_measure.stdout", "advise: ranked by costs measured in this run"),
    ("advise_costs/measured/*", "advise: ranked by costs measured in this run"),
]

# The snapshot's own provenance files (never compared).
PROVENANCE_FILES = [
    ("snapshot_meta.txt", "the snapshot's BIN_DIR, SRC_DIR, host, date"),
    ("case_times.txt", "wall seconds of every step"),
    ("DONE", "the marker of a finished baseline: the git revision it snapshotted"),
]
