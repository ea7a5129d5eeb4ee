#!/usr/bin/env bash
# A behaviour snapshot of mfstab: a fixed, representative set of commands, each run in its own
# sub-folder of OUT_DIR with small sizes (5 minutes on 2 busy cores), so that two builds (before
# and after a restructuring, issue 27) can be compared with scripts/compare_snapshots.py.
#
#   bash scripts/snapshot_outputs.sh BIN_DIR OUT_DIR
#       BIN_DIR  the folder holding mfstab and mfstab-mpi (e.g. build/cli)
#       OUT_DIR  a new (or empty) folder for the snapshot
#   environment (optional):
#       SRC_DIR     the source tree whose shipped scenes and meshes are used (default: this
#                   script's tree); they are copied into each case folder and run by relative path,
#                   so no output records where the tree is
#       PYTHON_DIR  the folder of the Python module (default: BIN_DIR/../python)
#       CASES       a regular expression: run only the cases whose name matches (for trying the
#                   script; a full snapshot runs every case)
#
# What is recorded, in OUT_DIR:
#   commands.txt            every step's folder, label and exact command line (compared)
#   <case>/<step>.stdout, <step>.stderr, <step>.exit   what each command printed and its exit code
#   <case>/...              every file the commands wrote
#   snapshot_meta.txt, case_times.txt   BIN_DIR, SRC_DIR, host, date; seconds per step (not compared)
# A failing command is recorded (exit code and stderr), never skipped; the script itself exits 0
# when every step ran (whatever their exit codes), 2 on bad arguments. Measured: 137 commands in
# 243-427 s (2 cores, load average 7-14 from other jobs), 50 MB.
set -u
usage() { echo "usage: bash scripts/snapshot_outputs.sh BIN_DIR OUT_DIR" >&2; exit 2; }
[ $# -eq 2 ] || usage
[ -x "$1/mfstab" ] || { echo "snapshot: BIN_DIR '$1' holds no executable mfstab" >&2; exit 2; }
[ -x "$1/mfstab-mpi" ] || { echo "snapshot: BIN_DIR '$1' holds no executable mfstab-mpi" >&2; exit 2; }
BIN="$(cd "$1" && pwd)"
if [ -e "$2" ] && [ -n "$(ls -A "$2" 2>/dev/null)" ]; then
  echo "snapshot: OUT_DIR '$2' exists and is not empty (a snapshot goes into a new folder)" >&2
  exit 2
fi
mkdir -p "$2" || exit 2
OUT="$(cd "$2" && pwd)"
SRC="${SRC_DIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"
[ -d "$SRC" ] || { echo "snapshot: SRC_DIR '$SRC' is not a folder" >&2; exit 2; }
SRC="$(cd "$SRC" && pwd)"
PYDIR="${PYTHON_DIR:-$BIN/../python}"
ONLY="${CASES:-.}"
# the Python module's calls and the advisor's fixed costs (staged into case folders)
HELPER="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/snapshot_python.py"
[ -f "$HELPER" ] || { echo "snapshot: $HELPER is missing" >&2; exit 2; }

# the same environment for every command: the programs by name, one BLAS thread (as the main job
# and the tests), no progress bar, C locale (HOME: see the advisor's cost cache below)
export PATH="$BIN:$PATH"
export OPENBLAS_NUM_THREADS=1 MFSTAB_NO_PROGRESS=1 LC_ALL=C TZ=UTC
export PYTHONPATH="$PYDIR" PYTHONHASHSEED=0 MPLBACKEND=Agg
unset OMP_NUM_THREADS

{
  echo "bin_dir $BIN"
  echo "src_dir $SRC"
  echo "python_dir $PYDIR"
  echo "src_revision $(git -C "$SRC" rev-parse HEAD 2>/dev/null || echo unknown)"
  echo "host $(hostname), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "date $(date -u +%Y-%m-%dT%H:%M:%SZ), cases $ONLY"
} > "$OUT/snapshot_meta.txt"
echo "# each line: <case>/<step>: the command, run in OUT_DIR/<case> with BIN_DIR first on PATH" \
  > "$OUT/commands.txt"
: > "$OUT/case_times.txt"

# --- the shipped inputs, by file name (the tree's layout may change; the names stay) -------------
# Each case that needs them gets copies at solver/scenes/, solver/meshes/, analysis/meshes/,
# python/examples/ of its own folder; they are removed after the case (unless a command changed them).
SCENES=(bar_wave block_pull_3d chain_bridging chain_full_md chain_handshake nanoplate
        periodic_patch plate_pull taylor_bar)
find_shipped() { # relative path in today's tree -> the file in SRC (or nothing)
  if [ -f "$SRC/$1" ]; then echo "$SRC/$1"; return; fi
  find "$SRC" -path "$SRC/build*" -prune -o -path "$SRC/.git" -prune -o \
    -type f -name "$(basename "$1")" -print 2>/dev/null | sort | head -n 1
}
INPUTS=()
for s in "${SCENES[@]}"; do INPUTS+=("solver/scenes/$s.toml"); done
INPUTS+=(solver/meshes/taylor_bar.geo analysis/meshes/plate_with_hole.msh)
EXAMPLES=(python/examples/plot_map.py python/examples/plot_dispersion.py)
missing=0
for f in "${INPUTS[@]}" "${EXAMPLES[@]}"; do
  [ -n "$(find_shipped "$f")" ] || { echo "snapshot: shipped input $f not found in $SRC" >&2; missing=1; }
done
[ $missing = 0 ] || exit 2
compgen -G "$PYDIR/mfstab*.so" > /dev/null ||
  echo "snapshot: warning: no Python module mfstab in $PYDIR (the python case will record the failure)" >&2
# a scene shipped now that this fixed list does not know is named (it would need a case)
shopt -s nullglob
for f in "$SRC"/solver/scenes/*.toml; do
  n="$(basename "$f" .toml)"
  printf '%s\n' "${SCENES[@]}" | grep -qx "$n" ||
    echo "note: shipped scene $n.toml has no case in this snapshot" | tee -a "$OUT/notes.txt" >&2
done

stage_inputs() { # into the current folder, with the examples and this script's Python helper
  local f
  for f in "${INPUTS[@]}" "${EXAMPLES[@]}"; do
    mkdir -p "$(dirname "$f")" && cp "$(find_shipped "$f")" "$f"
  done
  cp "$HELPER" snapshot_python.py
}
unstage_inputs() { # remove the copies a case did not change, then the folders left empty
  local f
  for f in "${INPUTS[@]}" "${EXAMPLES[@]}"; do
    if [ -f "$f" ] && cmp -s "$f" "$(find_shipped "$f")"; then rm -f "$f"; fi
  done
  if [ -f snapshot_python.py ] && cmp -s snapshot_python.py "$HELPER"; then rm -f snapshot_python.py; fi
  rmdir -p solver/scenes solver/meshes analysis/meshes python/examples 2>/dev/null || true
}

# --- cases and steps ------------------------------------------------------------------------------
CASE="" CASE_ON=0 STEP_N=0
case_begin() { # NAME [stage]: a new folder; "stage" copies the shipped inputs into it
  CASE="$1"; STEP_N=0
  if ! [[ "$CASE" =~ $ONLY ]]; then CASE_ON=0; return; fi
  CASE_ON=1
  mkdir -p "$OUT/$CASE"
  cd "$OUT/$CASE" || exit 1
  [ "${2:-}" = stage ] && stage_inputs
  echo "== $CASE ($(date -u +%H:%M:%S))" >&2
}
case_end() {
  [ $CASE_ON = 1 ] || return 0
  cd "$OUT/$CASE" && unstage_inputs
  cd "$OUT" || exit 1
}
step() { # LABEL COMMAND ARGS...: run in the case folder, recording its line, output and exit code
  [ $CASE_ON = 1 ] || return 0
  local label="$1"; shift
  STEP_N=$((STEP_N + 1))
  local name; name="$(printf '%02d_%s' "$STEP_N" "$label")"
  { printf '%s/%s:' "$CASE" "$name"; printf ' %q' "$@"; printf '\n'; } >> "$OUT/commands.txt"
  local t0; t0="$(date +%s.%N)"
  "$@" > "$name.stdout" 2> "$name.stderr" < /dev/null
  local rc=$?
  echo "$rc" > "$name.exit"
  local t1; t1="$(date +%s.%N)"
  printf '%s/%s %.2f\n' "$CASE" "$name" "$(echo "$t1 - $t0" | bc)" >> "$OUT/case_times.txt"
  [ $rc = 0 ] || echo "   $name exited $rc" >&2
}
on() { [ $CASE_ON = 1 ]; }
T0=$SECONDS

# --- the command line itself: help of every command, version, usage errors -------------------------
case_begin help
step top mfstab --help
step version mfstab --version
step no_command mfstab
step unknown_command mfstab mapp
for c in map merge charts exact point figure1 chain run modes audit advise paper-table lattice-map \
         nanoplate-mm nanoplate bridging compare report taylor-bar; do
  step "$c" mfstab "$c" --help
done
step mpi_top mfstab-mpi --help
step mpi_map mfstab-mpi map --help
case_end

# --- the advisor's cost cache ----------------------------------------------------------------------
# mfstab advise ranks candidates by a cost it times on this machine and caches in
# $HOME/.cache/mfstab/advisor_costs.json. A timing cannot be snapshotted, and a ranking by it is not
# reproducible, so: the costs of every candidate are measured once here into a private HOME (this
# step's outputs are timings: compared for presence only), then replaced by fixed numbers, a hash of
# each candidate's label; every later advise step runs with HOME at this folder and reads them.
case_begin advise_costs stage
step measure env HOME=home mfstab advise --lambda1 1:1:1 --lambda2 1:1:1 --output-dir measured
step seed /usr/bin/python3 snapshot_python.py seed-costs home/.cache/mfstab/advisor_costs.json
case_end

# --- run: every shipped scene ---------------------------------------------------------------------
case_begin run_periodic_patch stage
step lagrangian_unstable mfstab run solver/scenes/periodic_patch.toml --output out/lagrangian
step eulerian_1.1 mfstab run solver/scenes/periodic_patch.toml --output out/eulerian \
  --set discretisation.kernel=eulerian --set state.lambda1=1.1 --set state.lambda2=1.0
step triangles_noise mfstab run solver/scenes/periodic_patch.toml --output out/noise \
  --set discretisation.arrangement=triangles --set state.lambda1=1.2 --set state.lambda2=0.9 \
  --set perturbation.kind=noise --set run.periods=20
step dry_run mfstab run solver/scenes/periodic_patch.toml --dry-run --output out/dry
step degenerate mfstab run solver/scenes/periodic_patch.toml --output out/degenerate \
  --set discretisation.kernel=eulerian
step bad_key mfstab run solver/scenes/periodic_patch.toml --set state.lambda11=1.0 --output out/bad
case_end

case_begin run_bar_wave stage
step default mfstab run solver/scenes/bar_wave.toml --output out/bar
step nodal mfstab run solver/scenes/bar_wave.toml --output out/bar_nodal \
  --set discretisation.integration=nodal --set bar.cells=200
case_end

S=(--set plate.pull_velocity=0.5 --set run.end_time=4e-3 --set plate.velocity_noise=1e-6
   --set material.name=neo-hookean --set material.mu=1 --set material.lame_lambda=0.2)
case_begin run_plate_pull stage
step default mfstab run solver/scenes/plate_pull.toml --output out/plate
step traction mfstab run solver/scenes/plate_pull.toml --output out/traction --set plate.traction=0.01 \
  --set run.end_time=4e-4
step eulerian_faults mfstab run solver/scenes/plate_pull.toml --output out/plate_eulerian \
  --set discretisation.kernel=eulerian "${S[@]}"
step lagrangian_audited mfstab run solver/scenes/plate_pull.toml --output out/plate_lagrangian "${S[@]}"
step preflight mfstab run solver/scenes/plate_pull.toml --preflight \
  --set discretisation.kernel=eulerian --set audit.lambda1=0.9:1.2:4
step audit_eulerian mfstab audit out/plate_eulerian --plot audit/plate_eulerian
step audit_lagrangian mfstab audit out/plate_lagrangian --plot audit/plate_lagrangian --fail-on unstable
step audit_cached mfstab audit out/plate_lagrangian --no-plot
step advise_from_run env HOME=../advise_costs/home mfstab advise --run out/plate_lagrangian --kernels lagrangian \
  --integrations stress-points --arrangements triangles --weights quartic,cubic --supports 2 \
  --output-dir advice_run
case_end

case_begin run_block_pull_3d stage
step default mfstab run solver/scenes/block_pull_3d.toml --output out/block \
  --set plate.cells1=10 --set plate.cells2=4 --set plate.cells3=3
step eulerian mfstab run solver/scenes/block_pull_3d.toml --output out/block_eulerian \
  --set discretisation.kernel=eulerian --set plate.cells1=8 --set plate.cells2=3 --set plate.cells3=2 \
  --set run.end_time=4e-4
step audit mfstab audit out/block_eulerian --plot audit/block_eulerian
case_end

case_begin run_chain stage
for m in full_md bridging handshake; do
  step "$m" mfstab run "solver/scenes/chain_$m.toml" --output "out/$m"
done
case_end

case_begin run_nanoplate stage
step default mfstab run solver/scenes/nanoplate.toml --output out/nanoplate --set loading.steps=5
step visibility mfstab run solver/scenes/nanoplate.toml --output out/visibility \
  --set plate.crack_rule=visibility --set plate.particles=12 --set loading.steps=4
case_end

case_begin run_taylor_bar stage
step quarter mfstab run solver/scenes/taylor_bar.toml --output out/taylor \
  --set run.end_time=1.5e-5 --set run.output_every=50
case_end

# --- map: 2D option sets, 3D, tiles, MPI ----------------------------------------------------------
G=(--lambda1 0.5:3:11 --lambda2 0.5:3:11)
case_begin map_2d
step default mfstab map "${G[@]}" --output default.csv --plot default --vtk default.vti
step eulerian mfstab map --kernel eulerian "${G[@]}" --output eulerian.csv --plot eulerian
step eulerian_scaled mfstab map --kernel eulerian --eulerian-support scaled "${G[@]}" --output eulerian_scaled.csv
step nodal mfstab map --integration nodal "${G[@]}" --output nodal.csv
step eulerian_nodal mfstab map --kernel eulerian --integration nodal "${G[@]}" --output eulerian_nodal.csv
step triangles mfstab map --arrangement triangles "${G[@]}" --output triangles.csv
step eulerian_triangles mfstab map --kernel eulerian --integration stress-points --arrangement triangles \
  --weight quartic --support 2 "${G[@]}" --output eulerian_triangles.csv
step cubic mfstab map --weight cubic "${G[@]}" --output cubic.csv
step wendland mfstab map --weight wendland-c2 --support 2.5 "${G[@]}" --output wendland.csv
step shepard mfstab map --gradient shepard "${G[@]}" --output shepard.csv
step sph mfstab map --gradient sph --integration nodal "${G[@]}" --output sph.csv
step eulerian_shepard mfstab map --kernel eulerian --gradient shepard "${G[@]}" --output eulerian_shepard.csv
step neo_hookean mfstab map --material neo-hookean --mu 1 --lame-lambda 0.2 "${G[@]}" --output neo_hookean.csv
step stvk mfstab map --material stvk --mu 1 --lame-lambda 2 "${G[@]}" --output stvk.csv
step stabilised mfstab map --integration nodal --stabilisation 0.1 "${G[@]}" --output stabilised.csv
step general_path mfstab map --general-path --lambda1 0.6:1.6:5 --lambda2 0.6:1.6:5 --output general.csv
step shear_axes mfstab map --kernel eulerian --axes lambda1:gamma --lambda1 0.6:1.6:9 --gamma -0.6:0.6:9 \
  --lambda2 1 --output shear.csv --plot shear
step rotation mfstab map --kernel eulerian --rotation 30 "${G[@]}" --output rotated.csv --plot rotated
step k_samples mfstab map --k-samples 8 --no-boundary "${G[@]}" --output k8.csv
step one_thread mfstab map --threads 1 "${G[@]}" --output one_thread.csv
step bad_kernel mfstab map --kernel eulerain "${G[@]}" --output bad.csv
step bad_support mfstab map --support 20 "${G[@]}" --output bad.csv
step eulerian_sph mfstab map --kernel eulerian --gradient sph "${G[@]}" --output bad.csv
case_end

case_begin map_3d
step centre mfstab map --dimension 3 --lambda3 1.2 --lambda1 0.5:3:5 --lambda2 0.5:3:5 --k-samples 4 \
  --output centre.csv
step tetrahedra_eulerian mfstab map --dimension 3 --arrangement tetrahedra --kernel eulerian \
  --lambda1 0.8:1.4:4 --lambda2 0.8:1.4:4 --k-samples 4 --output tetrahedra.csv
case_end

case_begin exact
step paper mfstab exact --lambda1 0.5:3:21 --lambda2 0.5:3:21 --output exact.csv
step neo_hookean mfstab exact --material neo-hookean --mu 1 --lame-lambda 0.2 --lambda1 0.5:3:11 \
  --lambda2 0.5:3:11 --output exact_nh.csv
case_end

case_begin point
step eulerian mfstab point --kernel eulerian --lambda1 1.1 --lambda2 1.0
step branches mfstab point --kernel eulerian --lambda1 1.1 --lambda2 1 --output branches.csv --plot branches
step lagrangian mfstab point --kernel lagrangian --lambda1 1.1 --lambda2 1.0 --output lagrangian.csv
step triangles mfstab point --kernel lagrangian --arrangement triangles --lambda1 1.1 --lambda2 1.0
step sph_F mfstab point --gradient sph --integration nodal --F 1.1,0.3,0,0.9 --output sph.csv
step shear_rotation mfstab point --kernel eulerian --lambda1 1.2 --lambda2 0.9 --shear 0.1 --rotation 30
step general_path mfstab point --kernel eulerian --lambda1 1.2 --lambda2 0.9 --general-path
step stabilised mfstab point --integration nodal --stabilisation 0.1
step tetrahedra_3d mfstab point --dimension 3 --arrangement tetrahedra --F 1.05,0.1,0,0,0.98,0,0,0,1.01 \
  --k-samples 8 --output tet.json
step centre_3d mfstab point --dimension 3 --kernel eulerian --lambda1 1.1 --lambda2 1.0 --lambda3 1.0 \
  --k-samples 6
step fail_on mfstab point --kernel eulerian --lambda1 1.1 --lambda2 1.0 --fail-on unstable
step bad_F mfstab point --F 1,0,0,-1
case_end

case_begin tiles
for i in 0 1 2 3; do
  step "tile$i" mfstab map --lambda1 0.5:3:21 --lambda2 0.5:3:21 --tile "$i/4" --output "t$i.csv"
done
step merge mfstab merge t0.csv t1.csv t2.csv t3.csv --output merged.csv
step untiled mfstab map --lambda1 0.5:3:21 --lambda2 0.5:3:21 --output untiled.csv
step merge_missing mfstab merge t0.csv t1.csv t3.csv --output bad.csv
case_end

case_begin mpi
step map_2ranks mpirun --allow-run-as-root -np 2 mfstab-mpi map --lambda1 0.5:3:21 --lambda2 0.5:3:21 --output mpi.csv
step eulerian_2ranks mpirun --allow-run-as-root -np 2 mfstab-mpi map --kernel eulerian --lambda1 0.5:3:11 --lambda2 0.5:3:11 \
  --output mpi_eulerian.csv
case_end

# --- modes: mesh, lattice, scene ------------------------------------------------------------------
case_begin modes stage
step mesh mfstab modes --mesh analysis/meshes/plate_with_hole.msh --output mesh/
step mesh_fixed mfstab modes --mesh analysis/meshes/plate_with_hole.msh --fix boundary --lambda1 2.2 \
  --lambda2 1.4 --output mesh_fixed/
step lattice mfstab modes --lattice 10 --integration nodal --output lattice/
step lattice_dense mfstab modes --lattice 4 --lambda1 1.1 --lambda2 1.0 --modes 32 --solver dense \
  --output lattice_dense/
step scene mfstab modes --scene solver/scenes/plate_pull.toml --output scene/
case_end

# --- the paper's figures and applications -----------------------------------------------------------
case_begin figure1
step small mfstab figure1 --resolution 21 --eulerian-resolution 11 --output-dir figures
step refused mfstab figure1 --kernel eulerian --output-dir refused
case_end

case_begin lattice_map
step small mfstab lattice-map --lambda1 0.8:1.3:11 --output-dir nanoscale
case_end

case_begin chain
step eulerian_shepard mfstab chain --kernel eulerian --gradient shepard --integration nodal --support 1.5 \
  --stretch 1.1
step lagrangian mfstab chain --stretch 1.2
step compressed mfstab chain --kernel eulerian --stretch 0.9
case_end

case_begin bridging stage
for what in figure7 figure8 energy spectrum speed; do
  step "$what" mfstab bridging "$what" --scenes solver/scenes --output-dir bridging
done
case_end

case_begin taylor_bar stage
step coarse_methods mfstab taylor-bar --scene solver/scenes/taylor_bar.toml --resolution coarse --methods \
  --output-dir taylor_bar
case_end

case_begin nanoplate stage
step quick mfstab nanoplate --scene solver/scenes/nanoplate.toml --nx 90 --ny 108 \
  --output-dir nanoplate/quick --paper-numbers nanoplate/paper_numbers.json --work-dir work/nanoplate_quick
case_end

case_begin nanoplate_mm
step small mfstab nanoplate-mm --nx 30 --ny 36 --steps 4 --output-dir nanoplate_mm --work-dir work/mm
case_end

case_begin advise
step box env HOME=../advise_costs/home mfstab advise --material neo-hookean --mu 1 --lame-lambda 0.2 --lambda1 0.9:1.3:5 \
  --lambda2 0.95:1.05:3 --kernels lagrangian,eulerian --integrations stress-points \
  --arrangements triangles --weights quartic --supports 2 --output-dir advice
step states env HOME=../advise_costs/home mfstab advise --states "1.1,0,0,0.95;1.2,0.05,0,1" --kernels lagrangian \
  --gradients corrected,shepard --integrations nodal,stress-points --arrangements centre \
  --weights quartic --supports 1.5:2.5:3 --output-dir advice_states
step empty env HOME=../advise_costs/home mfstab advise --lambda1 0.9:1.1:3 --lambda2 1:1:1 --kernels eulerian --gradients sph \
  --output-dir advice_empty
case_end

case_begin charts
step quick mfstab charts --quick --output-dir charts
case_end

case_begin compare
step lag mfstab map --kernel lagrangian --lambda1 0.5:3:26 --lambda2 0.5:3:26 --output lag.csv
step eul mfstab map --kernel eulerian --lambda1 0.5:3:26 --lambda2 0.5:3:26 --output eul.csv --vtk eul.vti
step eul_scaled mfstab map --kernel eulerian --eulerian-support scaled --lambda1 0.5:3:26 \
  --lambda2 0.5:3:26 --output eul_scaled.csv
step compare mfstab compare lag.csv eul.csv eul_scaled.csv --output areas.csv --plot kernels
step report mfstab report eul.csv --output eul_report.html --branch-states 50
case_end

# paper-table collects the applications' paper_numbers.json from the cases above, as the main job
# does from figures/ (links to their folders, not copies)
case_begin paper_table
on && mkdir -p input
on && for link in figure1:figure1/figures/figure1 nanoscale:lattice_map/nanoscale bridging:bridging/bridging \
            taylor_bar:taylor_bar/taylor_bar nanoplate:nanoplate/nanoplate; do
  ln -sfn "../../${link#*:}" "input/${link%%:*}"
done
step table mfstab paper-table --input-dir input --output paper_table.md
case_end

# --- the Python module ----------------------------------------------------------------------------
case_begin python stage
for what in point map dispersion modes run; do step "$what" /usr/bin/python3 snapshot_python.py "$what"; done
for ex in plot_map plot_dispersion; do step "$ex" /usr/bin/python3 "python/examples/$ex.py" "$ex.png"; done
case_end

echo "snapshot: $(wc -l < "$OUT/commands.txt") commands in $((SECONDS - T0)) s into $OUT" >&2
echo "total_seconds $((SECONDS - T0))" >> "$OUT/case_times.txt"
exit 0
