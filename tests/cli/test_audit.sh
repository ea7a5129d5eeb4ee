#!/usr/bin/env bash
# mfstab audit, run --preflight and --fail-on: exit codes (0 pass, 4 a method-only instability,
# 2 bad input) and, for bad input, that no audit file is written. A small plate pull with a
# compressible material fails with the Eulerian kernel and passes with the Lagrangian one.
set -u
mfstab="$1"
here="$(cd "$(dirname "$0")" && pwd)"
scene="$here/../../solver/scenes/plate_pull.toml"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail=0
compressible=(--set plate.pull_velocity=0.5 --set run.end_time=4e-3 --set plate.velocity_noise=1e-6
  --set material.name=neo-hookean --set material.mu=1 --set material.lame_lambda=0.2)

expect() { # expect <exit code> <what> <command...>
  local want="$1" what="$2"; shift 2
  "$@" > "$work/stdout.txt" 2> "$work/stderr.txt"
  local rc=$?
  if [ "$rc" -ne "$want" ]; then
    echo "FAILED ($what: exit $rc, expected $want): $*"; sed 's/^/    /' "$work/stderr.txt"; fail=1
  else
    echo "ok: $what (exit $rc)"
  fi
}

"$mfstab" run "$scene" --output "$work/eulerian" --set discretisation.kernel=eulerian \
  "${compressible[@]}" > /dev/null 2>&1 # faults (exit 3): the run the audit must flag
"$mfstab" run "$scene" --output "$work/lagrangian" "${compressible[@]}" > /dev/null 2>&1

expect 0 "audit of the failing run without a gate" "$mfstab" audit "$work/eulerian" --no-plot
expect 4 "audit --fail-on unstable, Eulerian plate" "$mfstab" audit "$work/eulerian" --fail-on unstable --no-plot
expect 0 "audit --fail-on neutral, Lagrangian plate" "$mfstab" audit "$work/lagrangian" --fail-on neutral --no-plot
for f in audit.json audit.pvd audit_000000.vtu audit_states.csv audit_cache.bin; do
  [ -f "$work/eulerian/$f" ] || { echo "FAILED: audit wrote no $f"; fail=1; }
done
grep -q 'Name="verdict_2_unstable"' "$work/eulerian/audit_000001.vtu" ||
  { echo "FAILED: the audit frame lacks its verdict legend"; fail=1; }
expect 4 "point --fail-on unstable, Eulerian in tension" "$mfstab" point --kernel eulerian --lambda1 1.05 --lambda2 1 --fail-on unstable
expect 0 "point --fail-on unstable, Lagrangian in tension" "$mfstab" point --lambda1 1.05 --lambda2 1 --fail-on unstable
expect 4 "preflight of a declared range, Eulerian" "$mfstab" run "$scene" --preflight --set discretisation.kernel=eulerian --set audit.lambda1=0.9:1.2:4
expect 0 "preflight of a declared range, Lagrangian" "$mfstab" run "$scene" --preflight --set audit.lambda1=0.9:1.2:4 --set audit.lambda2=0.95:1.05:3

# bad input: exit 2, the file or value named, no audit output
bad() { # bad <text> <run folder> <arguments...>
  local want="$1" dir="$2"; shift 2
  rm -f "$dir"/audit*
  "$mfstab" audit "$dir" "$@" > "$work/stdout.txt" 2> "$work/stderr.txt"
  local rc=$?
  if [ "$rc" -ne 2 ]; then
    echo "FAILED (exit $rc, expected 2): audit $dir $*"; fail=1
  elif ! grep -qF -- "$want" "$work/stderr.txt"; then
    echo "FAILED (message lacks '$want')"; sed 's/^/    /' "$work/stderr.txt"; fail=1
  elif ls "$dir" | grep -q '^audit'; then
    echo "FAILED (audit files written for bad input): $want"; fail=1
  else
    echo "ok: bad input: $want"
  fi
}
mkdir -p "$work/empty"
bad "is not a run of mfstab run" "$work/empty"
bad "--fail-on = 'sometimes': allowed are never, unstable, neutral" "$work/lagrangian" --fail-on sometimes
bad "audit tolerance = 0.5" "$work/lagrangian" --tolerance 0.5
# a scene changed since the run
cp "$scene" "$work/scene.toml"
"$mfstab" run "$work/scene.toml" --output "$work/changed" > /dev/null 2>&1
sed -i 's/^support = 2.0/support = 2.5/' "$work/scene.toml"
bad "discretisation.support = 2.5, the run used 2" "$work/changed"
rm "$work/scene.toml"
bad "is missing" "$work/changed"
# frames of different point counts: frame 1 replaced by a frame of a smaller plate
"$mfstab" run "$scene" --output "$work/small" --set plate.cells1=10 > /dev/null 2>&1
cp -r "$work/lagrangian" "$work/mixed"
cp "$work/small/stress_points_000001.vtu" "$work/mixed/stress_points_000001.vtu"
bad "frames of one run share their points" "$work/mixed"
# frames written as ASCII are audited alike (the same counts as the binary frames' audit)
"$mfstab" run "$scene" --output "$work/ascii" "${compressible[@]}" --set run.vtk_format=ascii > /dev/null 2>&1
expect 0 "audit of a run with ASCII frames" "$mfstab" audit "$work/ascii" --no-plot
"$mfstab" audit "$work/lagrangian" --no-plot > /dev/null 2>&1
/usr/bin/python3 - "$work" <<'PY' || fail=1
import json, sys
a, b = (json.load(open(sys.argv[1] + "/%s/audit.json" % r)) for r in ("ascii", "lagrangian"))
same = [x["count"] for x in a["frames"]] == [x["count"] for x in b["frames"]]
print("ok: ASCII and binary frames give the same audit" if same else "FAILED: ASCII and binary audits differ")
sys.exit(0 if same else 1)
PY
# det F <= 0 in a frame (edited in the ASCII run's text)
cp -r "$work/ascii" "$work/inverted"
# (the F array's first entry, F11 of point 0, made negative)
awk '/Name="F"/ { print; getline; sub(/^ */, "-"); print; next } { print }' \
  "$work/inverted/stress_points_000002.vtu" > "$work/f.vtu" && mv "$work/f.vtu" "$work/inverted/stress_points_000002.vtu"
bad "det F = " "$work/inverted"
exit $fail
