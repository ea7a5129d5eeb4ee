#!/usr/bin/env bash
# A corpus of bad inputs (issue 15): each must exit with 2, name the offending key, option, value
# or file in its message, and write no file. Numbers on the command line and in scenes (non-finite,
# out of range, integers that would wrap), model sizes beyond the machine's memory, malformed
# meshes, checkpoints, map tiles and sidecars, and a run folder holding another run.
set -u
mfstab="$1"
here="$(cd "$(dirname "$0")" && pwd)"
scenes="$here/../../solver/scenes"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail=0
cases=0
out="$work/out" # every case writes (if at all) below here; it must stay empty

# bad <expected text in the message> <arguments...>
bad() {
  local want="$1"; shift
  cases=$((cases + 1))
  rm -rf "$out"; mkdir -p "$out"
  "$mfstab" "$@" > "$work/stdout.txt" 2> "$work/stderr.txt"
  local rc=$?
  local written
  written="$(find "$out" -type f | head -3)"
  if [ "$rc" -ne 2 ]; then
    echo "FAILED (exit $rc, expected 2): mfstab $*"; fail=1
  elif ! grep -qF -- "$want" "$work/stderr.txt"; then
    echo "FAILED (message lacks '$want'): mfstab $*"; sed 's/^/    /' "$work/stderr.txt"; fail=1
  elif [ -n "$written" ]; then
    echo "FAILED (wrote $written): mfstab $*"; fail=1
  else
    echo "ok: $want"
  fi
}
csv="$out/m.csv"
patch=(run "$scenes/periodic_patch.toml" --output "$out/run")
bar=(run "$scenes/bar_wave.toml" --output "$out/run")
plate=(run "$scenes/plate_pull.toml" --output "$out/run")
chain=(run "$scenes/chain_bridging.toml" --output "$out/run")

# the molecular chain (issue 13): overlap, weights, coverage, step
bad "bridging overlap = 0.5 h" "${chain[@]}" --set bridging.overlap=0.5
bad "must be 1 (a partition of unity)" "${chain[@]}" --set bridging.md_weight_right=0.3
bad "would not be covered by the continuum" "${chain[@]}" --set chain.particles=5
bad "bridging.multipliers = 'exact': allowed are consistent, lumped" "${chain[@]}" --set bridging.multipliers=exact
bad "run.dt = 0.5 tau" "${chain[@]}" --set run.dt=0.5

# the nanoplate (issue 12): lattice spacing, LJ constants, crack, load step, particles on the crack
nano=(run "$scenes/nanoplate.toml" --output "$out/run" --set plate.atoms_x=20 --set plate.atoms_y=24)
bad "material.spacing = -1" "${nano[@]}" --set material.spacing=-1
bad "material.spacing = 0" "${nano[@]}" --set material.spacing=0
bad "material.epsilon = 0" "${nano[@]}" --set material.epsilon=0
bad "material.sigma = -2" "${nano[@]}" --set material.sigma=-2
bad "material.cutoff = -1" "${nano[@]}" --set material.cutoff=-1
bad "plate.crack_fraction = 1.2" "${nano[@]}" --set plate.crack_fraction=1.2
bad "plate.crack_fraction = -0.1" "${nano[@]}" --set plate.crack_fraction=-0.1
bad "loading.strain / loading.steps = -1: the step's stretch" "${nano[@]}" --set loading.strain=-1 --set loading.steps=1
bad "lies on the crack line" "${nano[@]}" --set plate.particles=21
bad "plate.particles = 2" "${nano[@]}" --set plate.particles=2
bad "plate.crack_rule = 'opaque'" "${nano[@]}" --set plate.crack_rule=opaque
bad "plate.diffraction_exponent = 0.5" "${nano[@]}" --set plate.diffraction_exponent=0.5
bad "--crack-rules = 'shadow': allowed are visibility, diffraction" nanoplate --scene "$scenes/nanoplate.toml" --nx 20 --ny 24 --crack-rules diffraction,shadow --output-dir "$out/np" --work-dir "$out/npw"
bad "--crack-rules lists 'visibility' twice" nanoplate --scene "$scenes/nanoplate.toml" --nx 20 --ny 24 --crack-rules visibility,visibility --output-dir "$out/np" --work-dir "$out/npw"
bad "material.spacing = -1" nanoplate --scene "$scenes/nanoplate.toml" --set material.spacing=-1 --nx 20 --ny 24 --output-dir "$out/np" --work-dir "$out/npw"
bad "--stress-particles = 25" nanoplate --scene "$scenes/nanoplate.toml" --nx 20 --ny 24 --particles 20,30 --stress-particles 25 --output-dir "$out/np" --work-dir "$out/npw"
bad "'/nonexistent/lmp'" nanoplate --scene "$scenes/nanoplate.toml" --nx 20 --ny 24 --lmp /nonexistent/lmp --output-dir "$out/np" --work-dir "$out/npw"

# point: stretches, shear, F, lambda3
bad "--lambda1 = inf" point --lambda1 inf
bad "--lambda1 = nan" point --lambda1 nan
bad "--lambda1 = 1e+200" point --lambda1 1e200
bad "--lambda1 = -1" point --lambda1 -1
bad "--lambda2 = inf" point --lambda2 inf
bad "--lambda2 = 0" point --lambda2 0
bad "--shear = inf" point --shear inf
bad "--shear = 1e+10" point --shear 1e10
bad "--rotation = inf" point --rotation inf
bad "--F entry = 'inf'" point --F 1,0,0,inf
bad "--F entry = 'nan'" point --F nan,0,0,1
bad "--F entry = 1e+300" point --F 1e300,0,0,1
bad "--lambda3 = inf" point --dimension 3 --lambda3 inf
bad "--lambda3 = -2" point --dimension 3 --lambda3 -2
bad "--lambda1 = inf" point --dimension 3 --lambda1 inf
# chain
bad "--stretch = inf" chain --stretch inf
bad "--stretch = nan" chain --stretch nan
bad "--stretch = 1e+200" chain --stretch 1e200
bad "--stretch = 0" chain --stretch 0
# map: ranges name the end at fault, the grid size is budgeted
bad "--lambda1 upper end 1e+300" map --lambda1 1:1e300:3 --lambda2 1:2:3 --output "$csv"
bad "--lambda1 upper end nan" map --lambda1 1:nan:3 --lambda2 1:2:3 --output "$csv"
bad "--lambda1 lower end inf" map --lambda1 inf:2:3 --lambda2 1:2:3 --output "$csv"
bad "--lambda2 lower end -inf" map --lambda1 1:2:3 --lambda2 -inf:2:3 --output "$csv"
bad "--lambda2 upper end 1000" map --lambda1 1:2:3 --lambda2 1:1000:3 --output "$csv"
bad "--gamma upper end inf" map --axes lambda1:gamma --gamma -1:inf:3 --output "$csv"
bad "--gamma lower end -100000" map --axes lambda1:gamma --gamma -1e5:1:3 --output "$csv"
bad "--lambda2 = 'nan'" map --axes lambda1:gamma --lambda2 nan --output "$csv"
bad "--lambda2 = 1e+200" map --axes lambda1:gamma --lambda2 1e200 --output "$csv"
bad "--lambda1 = '1:2:4294967316'" map --lambda1 1:2:4294967316 --output "$csv"
bad "expected lo:hi:n" map --lambda1 1:2:3.5 --output "$csv"
bad "grid of 100000 x 100000 states" map --lambda1 1:2:100000 --lambda2 1:2:100000 --output "$csv"
bad "--lambda3 = inf" map --dimension 3 --lambda3 inf --output "$csv"
bad "--boundary-tolerance = inf" map --boundary-tolerance inf --output "$csv"
bad "--boundary-tolerance = -1" map --boundary-tolerance -1 --output "$csv"
bad "--rotation = nan" map --rotation nan --output "$csv"
bad "--support = inf: must be a finite number" map --support inf --output "$csv"
bad "--stabilisation = 11: allowed 0 to 10" map --stabilisation 11 --output "$csv"
bad "--tile = '0/4294967297'" map --tile 0/4294967297 --output "$csv"
# run: every scene number finite, integers whole and in range, sizes budgeted
bad "run.end_time = inf" "${patch[@]}" --set run.end_time=inf
bad "run.end_time = nan" "${patch[@]}" --set run.end_time=nan
bad "run.dt = nan" "${patch[@]}" --set run.dt=nan
bad "run.dt = inf" "${patch[@]}" --set run.dt=inf
bad "run.periods = inf" "${patch[@]}" --set run.periods=inf
plastic=(run "$scenes/plastic_patch.toml" --output "$out/run") # the patch in J2 plastic flow
bad "state.plastic_strain = -0.1: must be >= 0" "${plastic[@]}" --set state.plastic_strain=-0.1
bad "allowed >= 0.0057129" "${plastic[@]}" --set state.plastic_strain=0.001
bad "state.strain_rate = 0 1/s: allowed (0, 1e6]" "${plastic[@]}" --set state.strain_rate=0
bad "unknown key(s) state.plastic_strian" "${plastic[@]}" --set state.plastic_strian=0.01
bad "inside the yield surface" "${plastic[@]}" --set state.lambda1=1.001 --set state.lambda2=1
bad "allowed in dimension 2" "${plastic[@]}" --set scene.dimension=1
bad "run.dt_safety = nan" "${patch[@]}" --set run.dt_safety=nan
bad "run.output_every = 0" "${patch[@]}" --set run.output_every=0
bad "run.output_every must be an integer" "${patch[@]}" --set run.output_every=2.5
bad "run.vtk_format = 'xml': allowed are binary, ascii" "${patch[@]}" --set run.vtk_format=xml
bad "run.max_steps = 9223372036854775807" "${patch[@]}" --set run.max_steps=9223372036854775807
bad "run.checkpoint_every = -1" "${patch[@]}" --set run.checkpoint_every=-1
bad "run.threads = 0" "${patch[@]}" --set run.threads=0
bad "run.threads = 4294967297" "${patch[@]}" --set run.threads=4294967297
bad "run.stop_amplitude = inf" "${patch[@]}" --set run.stop_amplitude=inf
bad "state.lambda1 = inf" "${patch[@]}" --set state.lambda1=inf
bad "state.lambda1 = 1e+200" "${patch[@]}" --set state.lambda1=1e200
bad "state.lambda2 = nan" "${patch[@]}" --set state.lambda2=nan
bad "patch.cells = 4294967304" "${patch[@]}" --set patch.cells=4294967304
bad "patch.cells must be an integer" "${patch[@]}" --set patch.cells=1e3
bad "perturbation.amplitude = nan" "${patch[@]}" --set perturbation.amplitude=nan
bad "perturbation.m1 = 4294967297" "${patch[@]}" --set perturbation.m1=4294967297
bad "perturbation.seed = -1" "${patch[@]}" --set perturbation.seed=-1
bad "discretisation.spacing = inf" "${patch[@]}" --set discretisation.spacing=inf
bad "discretisation.support = nan" "${patch[@]}" --set discretisation.support=nan
bad "material.density = inf" "${patch[@]}" --set material.density=inf
bad "material.mu = nan" "${patch[@]}" --set material.name=neo-hookean --set material.mu=nan
# finite but absurd: each refused with its allowed range
bad "plate.ramp_time = -1: allowed 0 to" "${plate[@]}" --set plate.ramp_time=-1
bad "plate.pull_velocity = 1e+09: allowed" "${plate[@]}" --set plate.pull_velocity=1e9
bad "plate.traction = 1e+20: allowed" "${plate[@]}" --set plate.traction=1e20
bad "discretisation.spacing = 1e+10: allowed" "${plate[@]}" --set discretisation.spacing=1e10
bad "material.density = 1e+30: allowed" "${plate[@]}" --set material.density=1e30
bad "material.mu = 1e+300: allowed" "${plate[@]}" --set material.name=neo-hookean --set material.mu=1e300
bad "run.end_time = 1e+20: allowed" "${plate[@]}" --set run.end_time=1e20
bad "pulse.velocity = 1e+12: allowed" "${bar[@]}" --set pulse.velocity=1e12
bad "perturbation.amplitude = 10: allowed" "${patch[@]}" --set perturbation.amplitude=10
# a mesh whose nodes are all held: nothing can vibrate (was a bare LAPACK error)
printf '$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 0.001 0 0\n3 0.001 0.001 0\n4 0 0.001 0\n$EndNodes\n$Elements\n2\n1 2 2 0 1 1 2 3\n2 2 2 0 1 1 3 4\n$EndElements\n' > "$work/square.msh"
bad "no free unknowns" modes --mesh "$work/square.msh" --fix boundary --output "$out/modes"
# advise: an empty candidate set (an empty list, or only refused pairs), a non-positive stretch,
# a run folder without frames, two ranges
bad "--kernels = ',': the candidate set is empty" advise --lambda1 1:1.1:2 --kernels , --output-dir "$out/adv"
# the Eulerian kernel refuses the sph gradient, so these two lists leave no candidate (was a crash)
bad "kernels 'eulerian' with gradients 'sph' leave no candidate" advise --lambda1 1:1.1:2 \
  --kernels eulerian --gradients sph --output-dir "$out/adv"
bad "allowed: add lagrangian to the kernels" advise --lambda1 1:1.1:2 --kernels eulerian \
  --gradients sph,sph --output-dir "$out/adv"
bad "--lambda1 lower end -1" advise --lambda1 -1:1:3 --output-dir "$out/adv"
bad "expected F11,F12,F21,F22" advise --states 1,0,0 --output-dir "$out/adv"
bad "det F = -1" advise --states=-1,0,0,1 --output-dir "$out/adv"
mkdir -p "$work/notarun"
bad "is not a run of mfstab run" advise --run "$work/notarun" --output-dir "$out/adv"
bad "give the deformation range once" advise --lambda1 1:1.1:2 --states 1,0,0,1 --output-dir "$out/adv"
# a sidecar holding a number beyond double (found by the tile fuzzer: it ended in std::terminate)
printf 'x\n' > "$work/big.csv"; printf '{"tile": {"index": 1e+706}}' > "$work/big.csv.json"
bad "big.csv.json' is not valid JSON" merge "$work/big.csv" --output "$out/m.csv"
# the model-size budget of --max-memory (GB), before the subcommand
bad "more than the budget --max-memory = 1e-05 GB" --max-memory 0.00001 "${plate[@]}"
bad "--max-memory = -1 GB" --max-memory -1 "${plate[@]}"
bad "scene.dimension = 4294967298" "${patch[@]}" --set scene.dimension=4294967298
bad "bar.cells = 4294967316" "${bar[@]}" --set bar.cells=4294967316
bad "bar.cells = 2000000000: the model needs about" "${bar[@]}" --set bar.cells=2000000000
bad "bar.cells = 19" "${bar[@]}" --set bar.cells=19
bad "pulse.velocity = inf" "${bar[@]}" --set pulse.velocity=inf
bad "pulse.centre = nan" "${bar[@]}" --set pulse.centre=nan
bad "plate.cells1 x cells2 = 100000 x 100000: the model needs about" "${plate[@]}" \
  --set plate.cells1=100000 --set plate.cells2=100000
bad "plate.cells2 = 4294967298" "${plate[@]}" --set plate.cells2=4294967298
bad "plate.pull_velocity = inf" "${plate[@]}" --set plate.pull_velocity=inf
bad "plate.traction = nan" "${plate[@]}" --set plate.traction=nan

# Gmsh meshes announcing absurd counts
mesh_v4() { # node-block count
  printf '$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 3 1 3\n2 1 0 %s\n1\n2\n3\n0 0 0\n1 0 0\n0 1 0\n$EndNodes\n' "$1"
}
mesh_v4 2000000000 > "$work/huge.msh"
mesh_v4 -5 > "$work/negative.msh"
printf '$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n-5\n$EndNodes\n' > "$work/negative2.msh"
printf '$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n$Elements\n900000000000\n$EndElements\n' > "$work/elements.msh"
bad "huge.msh', line 6: announces 2000000000 nodes in a block" modes --mesh "$work/huge.msh" --output "$out/modes"
bad "negative.msh', line 6: announces -5 nodes in a block" modes --mesh "$work/negative.msh" --output "$out/modes"
bad "negative2.msh', line 5: announces -5 nodes" modes --mesh "$work/negative2.msh" --output "$out/modes"
bad "elements.msh', line 11: announces 900000000000 elements" modes --mesh "$work/elements.msh" --output "$out/modes"

# A checkpoint whose header announces 2^31 values
ck="$work/ck"
mkdir -p "$ck"
{ printf 'MFSTCK01'; printf '\0\0\0\0\0\0\0\0'; printf '\0\0\0\0\0\0\0\0'; printf '\0\0\0\0\0\0\0\0'
  printf '\x8d\xed\xb5\xa0\xf7\xc6\xb0\x3e'; printf '\0\0\0\x80\0\0\0\0'; } > "$ck/checkpoint.bin"
cases=$((cases + 1))
"$mfstab" run "$scenes/periodic_patch.toml" --output "$ck" > /dev/null 2> "$work/stderr.txt"
rc=$?
if [ "$rc" -eq 2 ] && grep -qF "announces 2147483648 values" "$work/stderr.txt" &&
   [ "$(ls "$ck")" = "checkpoint.bin" ]; then
  echo "ok: checkpoint announcing 2^31 values"
else
  echo "FAILED (exit $rc): checkpoint announcing 2^31 values"; cat "$work/stderr.txt"; fail=1
fi

# A finished run folder is not silently rerun into
"$mfstab" run "$scenes/bar_wave.toml" --set bar.cells=40 --set run.end_time=1e-6 --set run.vtk=false \
  --output "$work/done" > /dev/null 2>&1
cp -r "$work/done" "$work/done_before"
cases=$((cases + 1))
"$mfstab" run "$scenes/bar_wave.toml" --set bar.cells=40 --set run.end_time=1e-6 --set run.vtk=false \
  --output "$work/done" > /dev/null 2> "$work/stderr.txt"
rc=$?
if [ "$rc" -eq 2 ] && grep -qF "holds another run" "$work/stderr.txt" && grep -qF -- "--overwrite" "$work/stderr.txt" &&
   diff -r "$work/done" "$work/done_before" > /dev/null; then
  echo "ok: a finished run folder is refused without --overwrite and left as it was"
else
  echo "FAILED (exit $rc): rerun into a finished run folder"; cat "$work/stderr.txt"; fail=1
fi

# A map whose sidecar cannot be written leaves none of its files behind (all or nothing)
mkdir -p "$work/half" "$work/half/m.csv.json"
"$mfstab" map --lambda1 1:2:3 --lambda2 1:2:3 --no-boundary --output "$work/half/m.csv" > /dev/null 2> "$work/stderr.txt"
rc=$?
if [ "$rc" -ne 0 ] && grep -qF "m.csv.json" "$work/stderr.txt" &&
   [ "$(find "$work/half" -type f | wc -l)" -eq 0 ]; then
  echo "ok: a map whose sidecar cannot be written writes none of its files"
else
  echo "FAILED (exit $rc): half-written map"; cat "$work/stderr.txt"; find "$work/half"; fail=1
fi

# merge: tiles and sidecars that are not what mfstab map --tile writes
"$mfstab" map --kernel eulerian --lambda1 0.9:1.1:3 --lambda2 0.9:1.1:2 --tile 0/2 --output "$work/t0.csv" > /dev/null
"$mfstab" map --kernel eulerian --lambda1 0.9:1.1:3 --lambda2 0.9:1.1:2 --tile 1/2 --output "$work/t1.csv" > /dev/null
variant() { # name, sed script on t1.csv (the CSV); sidecar copied
  sed "$2" "$work/t1.csv" > "$work/$1.csv"; cp "$work/t1.csv.json" "$work/$1.csv.json"
}
variant cols '2s/,[^,]*$//'
variant word '2s/^\([^,]*,[^,]*,[^,]*\),[^,]*/\1,oops/'
variant verdict '2s/^\([^,]*,[^,]*\),[a-z]*/\1,wobbly/'
variant state '2s/^[^,]*,/7,/'
variant header '1s/.*/a,b,c/'
head -c 300 /dev/urandom > "$work/binary.csv"; cp "$work/t1.csv.json" "$work/binary.csv.json"
bad "cols.csv', line 2: expected the 13 columns" merge "$work/t0.csv" "$work/cols.csv" --output "$csv"
bad "word.csv', line 2: column 4 = 'oops': expected a number" merge "$work/t0.csv" "$work/word.csv" --output "$csv"
bad "verdict.csv', line 2: verdict 'wobbly'" merge "$work/t0.csv" "$work/verdict.csv" --output "$csv"
bad "state.csv', line 2: state (7, " merge "$work/t0.csv" "$work/state.csv" --output "$csv"
bad "header.csv', line 1: expected the header" merge "$work/t0.csv" "$work/header.csv" --output "$csv"
bad "binary.csv', line 1" merge "$work/t0.csv" "$work/binary.csv" --output "$csv"
cp "$work/t1.csv" "$work/nokey.csv"; sed 's/"index": 1/"indx": 1/' "$work/t1.csv.json" > "$work/nokey.csv.json"
bad "nokey.csv.json': missing key 'tile.index'" merge "$work/nokey.csv" --output "$csv"
cp "$work/t1.csv" "$work/nogrid.csv"; sed 's/"grid"/"grod"/' "$work/t1.csv.json" > "$work/nogrid.csv.json"
bad "nogrid.csv.json': missing key 'grid'" merge "$work/t0.csv" "$work/nogrid.csv" --output "$csv"
cp "$work/t1.csv" "$work/broken.csv"; head -c 100 "$work/t1.csv.json" > "$work/broken.csv.json"
bad "broken.csv.json' is not valid JSON" merge "$work/t0.csv" "$work/broken.csv" --output "$csv"
cp "$work/t0.csv" "$work/gridn.csv"; sed 's/"n": 3/"n": "three"/' "$work/t0.csv.json" > "$work/gridn.csv.json"
cp "$work/t1.csv" "$work/gridn1.csv"; sed 's/"n": 3/"n": "three"/' "$work/t1.csv.json" > "$work/gridn1.csv.json"
bad "gridn.csv.json': record 'grid'" merge "$work/gridn.csv" "$work/gridn1.csv" --output "$csv"
bad "no sidecar" merge "$work/t0.csv" "$work/missing.csv" --output "$csv"

# mfstab point --scheme (issue 25): the scheme, its parameters by PySPH's names, dt, the viscosity
scheme=(point --scheme pysph-elastic --lambda1 1.05 --output "$out/p.json")
bad "--scheme 'pysph-elastik': allowed pysph-elastic" point --scheme pysph-elastik --output "$out/p.json"
bad "artificial_stress_eps = -0.1: allowed >= 0" "${scheme[@]}" --set artificial_stress_eps=-0.1
bad "artificial stress exponent n = 0: allowed n >= 1" "${scheme[@]}" --set n=0
bad "artificial stress exponent n = 0: allowed n >= 1" "${scheme[@]}" --set artificial_stress_n=0
bad "n = '2.5': allowed a whole number >= 1" "${scheme[@]}" --set n=2.5
bad "has no parameter 'epsilon'; allowed E, nu" "${scheme[@]}" --set epsilon=0.3
bad "PySPH kernel 'Gaussian': allowed are CubicSpline" "${scheme[@]}" --set kernel=Gaussian
bad "hdx = 'big': not a finite number" "${scheme[@]}" --set hdx=big
bad "nu = 0.5: allowed (-1, 0.5)" "${scheme[@]}" --set nu=0.5
bad "--set 'alpha': allowed NAME=VALUE" "${scheme[@]}" --set alpha
bad "--dt = -1e-05 s: allowed > 0" "${scheme[@]}" --dt -1e-5
bad "viscosity linearisation 'sometimes'" "${scheme[@]}" --viscosity sometimes
bad "--weight is not taken with --scheme" "${scheme[@]}" --weight cubic
bad "--plot is not taken with --scheme" map --scheme pysph-elastic --lambda1 1:1.1:2 --lambda2 1:1.1:2 --output "$csv" --plot "$out/p"
bad "--set belongs to --scheme" point --set alpha=1 --output "$out/p.csv"

# the Taylor bar (issue 11): material constants, a wall inside the bar, inverted/flat tetrahedra
taylor=(run "$scenes/taylor_bar.toml" --output "$out/run" --set "mesh.cache=\"$work/meshes\"")
bad "nu = 0.5" "${taylor[@]}" --set material.poisson_ratio=0.5
bad "sigma_y = -4e+08" "${taylor[@]}" --set material.yield_stress=-400
bad "already penetrates" "${taylor[@]}" --set wall.position=0.001
bad "discretisation.stabilisation = -0.1: allowed 0 to 10" "${taylor[@]}" --set discretisation.stabilisation=-0.1
bad "discretisation.stabilisation = nan" "${taylor[@]}" --set discretisation.stabilisation=nan
bad "stabilisation alpha = 0.1 with the eulerian kernel" "${taylor[@]}" --set discretisation.kernel=eulerian --set discretisation.stabilisation=0.1
tets='$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n5\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n'
printf "${tets}5 0.3 0.3 0.1\n\$EndNodes\n\$Elements\n2\n1 4 2 0 1 1 2 3 4\n2 4 2 0 1 1 3 2 5\n\$EndElements\n" > "$work/inverted.msh"
bad "inverted element 1" "${taylor[@]}" --set "mesh.file=\"$work/inverted.msh\"" --set 'taylor.model="full"'
printf "${tets}5 0.3 0.3 0\n\$EndNodes\n\$Elements\n2\n1 4 2 0 1 1 2 3 4\n2 4 2 0 1 1 2 3 5\n\$EndElements\n" > "$work/flat.msh"
bad "degenerate element 1" "${taylor[@]}" --set "mesh.file=\"$work/flat.msh\"" --set 'taylor.model="full"'

# mfstab kernel (issue 25): the name, the convention, the support, a dimension the code lacks
kernel=(kernel --output "$out/k.json")
bad "weight = 'gauss': allowed are quartic, cubic" "${kernel[@]}" gauss
bad "--convention = 'dualsphysics': allowed are mfstab, pysph, sphinxsys, lammps" "${kernel[@]}" cubic --convention dualsphysics
bad "--support = 0" "${kernel[@]}" cubic --support 0
bad "--support = -2" "${kernel[@]}" cubic --support -2
bad "--hdx = 0" "${kernel[@]}" cubic --convention pysph --hdx 0
bad "--spacing = 0" "${kernel[@]}" cubic --spacing 0
bad "--dimension = 4" "${kernel[@]}" cubic --dimension 4
bad "Dim 1 not supported" "${kernel[@]}" wendland-c2 --convention pysph --dimension 1
bad "2D and 3D only" "${kernel[@]}" spiky --convention lammps --dimension 1
bad "sphinxsys has no such kernel" "${kernel[@]}" wendland-c6 --convention sphinxsys
bad "--support excludes --hdx" "${kernel[@]}" cubic --support 2 --hdx 1

echo "$cases bad inputs"
if [ "$cases" -lt 60 ]; then echo "FAILED: fewer than 60 cases"; fail=1; fi
exit "$fail"
