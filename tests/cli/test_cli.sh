#!/usr/bin/env bash
# Command-line behaviour: help texts, bad input (message naming the value, exit code 2, no file left
# behind), and a small map whose CSV, boundary and JSON sidecar are complete.
set -u
mfstab="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail=0
check() { # description, condition...
  local what="$1"; shift
  if "$@"; then echo "ok: $what"; else echo "FAILED: $what"; fail=1; fi
}

for sub in map exact point figure1 chain; do
  "$mfstab" "$sub" --help > "$work/help.txt" 2>&1
  check "$sub --help exits 0 and documents its options" grep -q -- "--" "$work/help.txt"
done

"$mfstab" map --support 0.5 --lambda1 1:2:3 --lambda2 1:2:3 --output "$work/bad.csv" 2> "$work/err.txt"
rc=$?
check "bad support ratio exits with 2" test "$rc" -eq 2
check "bad support ratio names the value and the range" grep -qF -- "--support = 0.5: allowed (1, 10]" "$work/err.txt"
check "no output file after bad input" test ! -e "$work/bad.csv"

"$mfstab" map --lambda1 -1:2:3 --lambda2 1:2:3 --output "$work/bad.csv" 2> "$work/err.txt"
check "non-positive stretch is refused" grep -q "stretches must be positive" "$work/err.txt"
"$mfstab" map --lambda1 1:2 --lambda2 1:2:3 --output "$work/bad.csv" 2> "$work/err.txt"
check "malformed range is refused with the expected form" grep -q "expected lo:hi:n" "$work/err.txt"
"$mfstab" map --kernel lagrangean --output "$work/bad.csv" 2> "$work/err.txt"
check "unknown kernel lists the allowed names" grep -q "allowed are lagrangian, eulerian" "$work/err.txt"
check "still no output file" test ! -e "$work/bad.csv"

"$mfstab" map --lambda1 0.8:3:9 --lambda2 0.8:3:9 --output "$work/m.csv" > "$work/out.txt"
check "small map exits 0" test $? -eq 0
check "map CSV header" grep -q "^lambda1,lambda2,verdict,min_omega2,growth_rate,k1,k2" "$work/m.csv"
check "map CSV has one row per state" test "$(($(wc -l < "$work/m.csv") - 1))" -eq 81
check "boundary file written" test -s "$work/m_boundary.csv"
check "sidecar records the discretisation" grep -q '"support_ratio": 2.0' "$work/m.csv.json"
check "sidecar records the version" grep -q '"version"' "$work/m.csv.json"
check "no temporary files left" test -z "$(ls "$work" | grep tmp)"

"$mfstab" point --kernel eulerian --lambda1 1.1 --lambda2 1.0 > "$work/point.txt"
check "point reports a verdict" grep -q "^verdict: unstable" "$work/point.txt"

scenes="$(dirname "$0")/../../solver/scenes"
"$mfstab" run "$scenes/periodic_patch.toml" --dry-run --set state.lambda1=1.3 --output "$work/dry" > "$work/dry.txt"
check "run --dry-run prints the parsed set-up with overrides" grep -q '"state.lambda1": "1.3"' "$work/dry.txt"
check "run --dry-run writes nothing" test ! -e "$work/dry"
"$mfstab" run "$scenes/periodic_patch.toml" --set run.periodz=3 --output "$work/bad_run" 2> "$work/err.txt"
rc=$?
check "unknown scene key exits with 2" test "$rc" -eq 2
check "unknown scene key is named" grep -q "unknown key(s) run.periodz" "$work/err.txt"
check "no output folder after a bad scene" test ! -e "$work/bad_run"
for scene in periodic_patch bar_wave plate_pull; do
  "$mfstab" run "$scenes/$scene.toml" --output "$work/$scene" > "$work/$scene.txt"
  check "shipped scene $scene runs" test $? -eq 0
  check "shipped scene $scene writes summary.json and a .pvd series" test -s "$work/$scene/summary.json" -a -s "$work/$scene/particles.pvd"
done
check "periodic patch twin check agrees" grep -q "twin check: agree" "$work/periodic_patch.txt"
check "run prints particle-steps per second" grep -q "particle-steps/s" "$work/periodic_patch.txt"

# tiles for job arrays: three tiles merged give the untiled map byte for byte
targs=(--kernel eulerian --lambda1 0.7:1.5:9 --lambda2 0.7:1.5:9 --boundary-tolerance 1e-2)
"$mfstab" map "${targs[@]}" --output "$work/whole.csv" > /dev/null
for i in 0 1 2; do "$mfstab" map "${targs[@]}" --tile "$i/3" --output "$work/tile$i.csv" > /dev/null; done
"$mfstab" merge "$work/tile2.csv" "$work/tile0.csv" "$work/tile1.csv" --output "$work/merged.csv" > /dev/null
check "merged tiles equal the untiled map" cmp -s "$work/whole.csv" "$work/merged.csv"
check "merged boundary equals the untiled boundary" cmp -s "$work/whole_boundary.csv" "$work/merged_boundary.csv"
"$mfstab" merge "$work/tile0.csv" "$work/tile1.csv" --output "$work/bad.csv" 2> "$work/err.txt"
check "a missing tile is refused" grep -q "got 2 tiles of a map split into 3" "$work/err.txt"
# sidecar_agrees <what> <python condition on w (whole), m (this map) and t (the tiles' sidecars)>
sidecar_agrees() {
  local what="$1" condition="$2" map="$3"
  check "$what" /usr/bin/python3 -c "
import json, sys
w, m = (json.load(open(f + '.json')) for f in ('$work/whole.csv', '$map'))
t = [json.load(open('$work/tile%d.csv.json' % i)) for i in range(3)]
header = open('$work/whole.csv').readline().strip().split(',')
sys.exit(0 if $condition else 1)"
}
sidecar_agrees "the merged sidecar names the columns as the serial one does" \
  "m['columns'] == w['columns'] and [c['name'] for c in m['columns']] == header" "$work/merged.csv"
sidecar_agrees "... its seconds are the tiles' sum, each tile's listed" \
  "m['tile_seconds'] == [x['seconds'] for x in t] and
   abs(m['seconds'] - sum(x['seconds'] for x in t)) <= 1e-12 * m['seconds']" "$work/merged.csv"
"$mfstab" map --tile 3/3 --output "$work/bad.csv" 2> "$work/err.txt"
check "a bad tile index is refused with the rule" grep -q "need 0 <= i < n" "$work/err.txt"

# MPI: two processes give the serial map byte for byte
mpi="$(dirname "$mfstab")/mfstab-mpi"
mpirun --allow-run-as-root --oversubscribe -np 2 "$mpi" map "${targs[@]}" --threads 1 --output "$work/mpi.csv" > "$work/mpi.txt" 2>&1
check "mfstab-mpi on 2 processes exits 0" test $? -eq 0
check "the MPI map equals the serial map" cmp -s "$work/whole.csv" "$work/mpi.csv"
check "the MPI boundary equals the serial boundary" cmp -s "$work/whole_boundary.csv" "$work/mpi_boundary.csv"
sidecar_agrees "the MPI sidecar names the columns as the serial one does" \
  "m['columns'] == w['columns']" "$work/mpi.csv"

mesh="$(dirname "$0")/../../analysis/meshes/plate_with_hole.msh"
"$mfstab" modes --mesh "$mesh" --output "$work/modes" > "$work/modes.txt"
check "modes runs on the shipped mesh" test $? -eq 0
check "modes finds the three rigid-body modes and calls the mesh stable" grep -q "verdict: stable (3 zero modes: 3 rigid expected, 0 spurious; 0 unstable)" "$work/modes.txt"
check "modes writes the table, the sidecar and the mode shapes" test -s "$work/modes/modes.csv" -a -s "$work/modes/modes.json" -a -s "$work/modes/mode_003.vtu"
check "modes records omega^2 in rad^2/s^2 for a mesh" grep -q '"omega2_unit": "rad^2/s^2"' "$work/modes/modes.json"
"$mfstab" modes --scene "$scenes/nanoplate.toml" --set plate.atoms_x=40 --set plate.atoms_y=46 --set plate.particles=10 --set loading.steps=2 --output "$work/modes_np" > "$work/modes_np.txt"
check "modes takes the nanoplate scene, in reduced units, at its loaded strain" \
  grep -q '"omega2_unit": "1/tau^2"' "$work/modes_np/modes.json"
check "the nanoplate's modes.json records the loaded strain" grep -q '"loaded_strain": 0.02' "$work/modes_np/modes.json"
"$mfstab" modes --mesh "$mesh" --fix boundary --lambda1 2.2 --lambda2 1.4 --output "$work/modes2" > "$work/modes2.txt"
check "a clamped plate stretched past the material's limit is unstable" grep -q "^verdict: unstable" "$work/modes2.txt"
"$mfstab" modes --mesh "$mesh" --lambda1 1.5 --output "$work/modes3" 2> "$work/err.txt"
check "a stretched free mesh is refused with the reason" grep -q "not in equilibrium" "$work/err.txt"

"$mfstab" modes --scene "$scenes/periodic_patch.toml" --set state.lambda1=1.2 --set state.lambda2=0.9 --set discretisation.integration=nodal --output "$work/modes4" > "$work/modes4.txt"
check "modes on a scene: nodal integration's six spurious zero modes on the periodic patch" grep -q "verdict: neutral (8 zero modes: 2 rigid expected, 6 spurious" "$work/modes4.txt"

# SIGINT: checkpoint and exit 130; the rerun resumes and ends bit-identical to an uninterrupted run
long=(--set state.lambda1=1.2 --set state.lambda2=0.9 --set discretisation.arrangement=triangles
      --set perturbation.kind=noise --set run.periods=20000 --set run.output_every=2000
      --set run.checkpoint_every=1000000)
"$mfstab" run "$scenes/periodic_patch.toml" "${long[@]}" --output "$work/whole" > /dev/null
"$mfstab" run "$scenes/periodic_patch.toml" "${long[@]}" --output "$work/parts" > /dev/null 2> "$work/sig.txt" &
pid=$!
sleep 1
kill -INT "$pid"
wait "$pid"
rc=$?
check "SIGINT exits with 130 after writing a checkpoint" test "$rc" -eq 130 -a -s "$work/parts/checkpoint.bin"
check "SIGINT message says how to resume" grep -q "run again to resume" "$work/sig.txt"
"$mfstab" run "$scenes/periodic_patch.toml" "${long[@]}" --output "$work/parts" > /dev/null 2>&1
check "resumed run removes its checkpoint" test ! -e "$work/parts/checkpoint.bin"
check "resumed time series is bit-identical" cmp -s "$work/whole/time_series.csv" "$work/parts/time_series.csv"
check "resumed final state is bit-identical" cmp -s "$(ls "$work"/whole/particles_*.vtu | tail -1)" "$(ls "$work"/parts/particles_*.vtu | tail -1)"

# Any plane F: --F, --shear, --rotation for point; (lambda1, gamma) axes for map.
"$mfstab" point --F 1.1,0.3,0,0.9 > "$work/pf.txt"
check "point --F exits 0 and prints the state" grep -q "state F = \[\[1.1, 0.3\], \[0, 0.9\]\]" "$work/pf.txt"
check "point reports what the quadrature points carry" grep -q "stress point at X/h = (0.5, 0.5): F_q" "$work/pf.txt"
"$mfstab" point --F 1.1,0.3,0 2> "$work/err.txt"
check "--F with three numbers exits 2" test $? -eq 2
check "--F names what it expects" grep -q "expected four numbers F11,F12,F21,F22" "$work/err.txt"
"$mfstab" point --F 1,0,0,-1 2> "$work/err.txt"
check "--F with det F < 0 is refused" grep -q "det F = -1, must be positive" "$work/err.txt"
"$mfstab" map --axes lambda1:gamma --lambda1 0.8:1.2:3 --gamma -0.2:0.2:3 --lambda2 0.95 --output "$work/g.csv" > /dev/null
check "map over (lambda1, gamma) exits 0" test $? -eq 0
check "its CSV names the gamma axis" grep -q "^lambda1,gamma,verdict" "$work/g.csv"
check "its sidecar records the fixed lambda2" grep -q '"lambda2": 0.95' "$work/g.csv.json"
"$mfstab" map --axes lambda1:gamma --lambda2 0.5:1:3 --output "$work/bad.csv" 2> "$work/err.txt"
check "a lambda2 range with shear axes is refused" grep -q "expected one finite number" "$work/err.txt"
"$mfstab" map --axes lambda2:gamma --output "$work/bad.csv" 2> "$work/err.txt"
check "unknown axes list the allowed ones" grep -q "allowed are lambda1:lambda2, lambda1:gamma" "$work/err.txt"
"$mfstab" map --kernel eulerian --gradient sph --output "$work/bad.csv" 2> "$work/err.txt"
check "Eulerian SPH is refused with the reason" grep -q "gradient 'sph' with the Eulerian kernel" "$work/err.txt"
check "no file after refused options" test ! -e "$work/bad.csv"

# 3D lattices: one state and a map over (lambda1, lambda2) at lambda3.
"$mfstab" point --dimension 3 --arrangement tetrahedra --F 1.05,0.1,0,0,0.98,0,0,0,1.01 --k-samples 4 --output "$work/p3.json" > "$work/p3.txt"
check "3D point exits 0 and names the lattice" grep -q "(3D, tetrahedra lattice)" "$work/p3.txt"
check "3D point JSON records the full F" grep -q '"quadrature_points_carry"' "$work/p3.json"
"$mfstab" map --dimension 3 --lambda3 1.2 --lambda1 0.8:2:3 --lambda2 0.8:2:3 --k-samples 4 --output "$work/m3.csv" > /dev/null
check "3D map exits 0" test $? -eq 0
check "3D map sidecar records lambda3 and dim 3" grep -q '"lambda3": 1.2' "$work/m3.csv.json"
"$mfstab" map --lambda3 1.2 --output "$work/bad.csv" 2> "$work/err.txt"
check "lambda3 != 1 in 2D is refused" grep -q "plane strain has lambda3 = 1" "$work/err.txt"
"$mfstab" point --dimension 3 --arrangement triangles 2> "$work/err.txt"
check "a 2D arrangement in 3D is refused" grep -q "arrangement 'triangles' is 2D" "$work/err.txt"
"$mfstab" point --dimension 4 2> "$work/err.txt"
check "dimension 4 is refused" grep -q "dimension = 4: allowed 2, 3" "$work/err.txt"

# taylor-bar into a fresh folder, then again: Table 1's rows of this resolution are replaced, those
# of another (a --full run's paper rows) kept
"$mfstab" taylor-bar --resolution coarse --output-dir "$work/tb" > "$work/tb.txt" 2>&1
check "taylor-bar writes Table 1's rows into a fresh folder" test -s "$work/tb/paper_numbers.json"
/usr/bin/python3 - "$work/tb/paper_numbers.json" <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))
t["rows"].append({"quantity": "Taylor bar final length (paper)", "unit": "mm", "paper": 21.47, "ours": 21.5, "note": "kept"})
json.dump(t, open(sys.argv[1], "w"))
PY
"$mfstab" taylor-bar --resolution coarse --output-dir "$work/tb" > "$work/tb.txt" 2>&1
check "... a second run keeps the other resolution's rows and replaces its own" /usr/bin/python3 -c "
import json, sys
rows = json.load(open(sys.argv[1]))['rows']
paper = [r for r in rows if '(paper)' in r['quantity']]
coarse = [r for r in rows if r['quantity'] == 'Taylor bar final length (coarse)']
sys.exit(0 if len(paper) == 1 and paper[0]['note'] == 'kept' and len(coarse) == 1 else 1)" "$work/tb/paper_numbers.json"

# mfstab kernel: its report and its JSON file, written whole (its bad inputs: test_bad_inputs.sh)
mkdir -p "$work/kernel"
"$mfstab" kernel cubic --convention pysph --hdx 1.3 --output "$work/kernel/cubic.json" \
  > "$work/cubic.txt" 2> "$work/stderr.txt"
check "kernel cubic --convention pysph --hdx 1.3 exits 0" test $? -eq 0
sed 's/^/    /' "$work/cubic.txt"
check "the cubic spline's W'' changes sign at r/h = 2/3" grep -qF "r/h = 0.666666666667" "$work/cubic.txt"
check "tension unstable at hdx = 1.3" grep -qF "tension: unstable" "$work/cubic.txt"
check "only the JSON file in its folder (no temporary left)" \
  test "$(ls "$work/kernel")" = "cubic.json"
check "the JSON file parses and records the command line and the verdicts" /usr/bin/python3 -c "
import json, sys
j = json.load(open(sys.argv[1]))
assert j['command_line'].endswith('--output ' + sys.argv[1]), j['command_line']
assert j['convention']['name_in_code'] == 'CubicSpline'
assert abs(j['h_over_dx'] - 1.3) < 1e-12 and abs(j['support_ratio'] - 2.6) < 1e-12
assert abs(j['normalisation']['integral'] - 1) < 1e-12
assert j['swegle']['tension'] == 'unstable' and j['swegle']['compression'] == 'stable'
assert j['fourier']['negative'] is True  # the cubic spline's 2D transform has negative lobes
" "$work/kernel/cubic.json"
"$mfstab" kernel --help > "$work/help.txt"
check "the help names the units and the conventions" grep -qF "R0/dx (dimensionless" "$work/help.txt"
exit $fail
