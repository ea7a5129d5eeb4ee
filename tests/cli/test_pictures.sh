#!/usr/bin/env bash
# Pictures of any result: `map --plot` draws the map it computed (parameters in the title), `compare`
# overlays several maps with the exact domain and tabulates their misclassified areas (each equal to
# the area its own `map` run recorded: two paths), and `figure1` refuses the options it cannot honour.
#   bash tests/cli/test_pictures.sh build/cli/mfstab
set -u
mfstab="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
fail=0
check() { # description, condition...
  local what="$1"; shift
  if "$@"; then echo "ok: $what"; else echo "FAILED: $what"; fail=1; fi
}
png() { test "$(head -c 8 "$1" | od -An -tx1 | tr -d ' ')" = "89504e470d0a1a0a"; }
grid=(--lambda1 0.5:3:11 --lambda2 0.5:3:11 --k-samples 6)
"$mfstab" map --kernel eulerian --support 2.5 "${grid[@]}" --output eul.csv --plot eul > out.txt 2>&1
check "map --plot exits 0" test $? -eq 0 || cat out.txt
check "map --plot writes a PNG and an SVG" png eul.png
check "map --plot writes its SVG" grep -q "<svg" eul.svg
check "the map's title names kernel, integration and support" \
  grep -q "title \"eulerian kernel, stress-points, centre, corrected, quartic, R0 = 2.5 h\"" eul.gp
check "the map's picture draws the exact boundary" grep -q "eul_exact_boundary.csv" eul.gp
"$mfstab" map --kernel lagrangian "${grid[@]}" --output lag.csv > /dev/null 2>&1
"$mfstab" map --kernel lagrangian --integration nodal "${grid[@]}" --output nodal.csv > /dev/null 2>&1
"$mfstab" compare lag.csv eul.csv nodal.csv --plot cmp --output areas.csv > cmp.txt 2>&1
check "compare exits 0" test $? -eq 0 || cat cmp.txt
check "compare draws a PNG" png cmp.png
check "the legend names what differs between the maps" \
  grep -q "title 'integration stress-points, kernel eulerian, R0/h 2.5' noenhanced" cmp.gp
/usr/bin/python3 - <<'PY' || fail=1
import csv, json
rows = list(csv.DictReader(open("areas.csv")))
ok = len(rows) == 3
print(("ok: " if ok else "FAILED: ") + "three rows in the table")
for r in rows:
    recorded = json.load(open(r["map"] + ".json"))["misclassified_area_vs_exact"]
    same = abs(float(r["misclassified_area"]) - recorded) <= 1e-11 * max(1.0, recorded)
    print(("ok: " if same else "FAILED: ") +
          f"{r['map']}: compare's area {r['misclassified_area']} is map's own {recorded}")
    ok = ok and same
# the Eulerian kernel misclassifies, the Lagrangian one (stress points) follows the material
areas = {r["map"]: float(r["misclassified_area"]) for r in rows}
good = areas["eul.csv"] > areas["lag.csv"]
print(("ok: " if good else "FAILED: ") + "the Eulerian map misclassifies more than the Lagrangian")
raise SystemExit(0 if ok and good else 1)
PY
"$mfstab" map --kernel lagrangian --lambda1 0.5:3:7 --lambda2 0.5:3:7 --output small.csv > /dev/null 2>&1
"$mfstab" compare lag.csv small.csv --plot never > err.txt 2>&1
check "compare refuses maps of two grids (exit 2)" test $? -eq 2
check "... naming the map" grep -q "map 'small.csv' has another grid than 'lag.csv'" err.txt
check "... and draws nothing" test ! -e never.png
for opt in "--kernel eulerian" "--integration nodal"; do
  # shellcheck disable=SC2086
  "$mfstab" figure1 $opt --resolution 5 --eulerian-resolution 5 --output-dir f1 > err.txt 2>&1
  check "figure1 $opt is refused (exit 2)" test $? -eq 2
  check "... by name" grep -q -- "${opt% *} = '${opt#* }': figure1 draws both kernels" err.txt
done
check "figure1 wrote nothing" test ! -e f1
exit $fail
