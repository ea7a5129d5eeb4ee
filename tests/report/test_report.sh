#!/usr/bin/env bash
# mfstab report in a browser: a small Eulerian map, its report opened in headless Chromium (Debian's
# chromium through playwright-core, installed into tests/report by scripts/install_dependencies.sh);
# a state is hovered (the tooltip shows its verdict and growth rate, as in the map's CSV) and
# clicked (the branch plot appears; its minima and growth rate are those of `mfstab point` at that
# state). The page must load nothing from the network. Exits 77 (skipped) without chromium, node
# or playwright-core. The screenshot is left in the folder given (the build's tests/ folder).
#   bash tests/report/test_report.sh build/cli/mfstab build/tests
set -u
mfstab="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
logdir="$(mkdir -p "$2" && cd "$2" && pwd)"
here="$(cd "$(dirname "$0")" && pwd)"
chromium="${CHROMIUM:-/usr/bin/chromium}"
for need in "$chromium" "$(command -v node)" "$here/node_modules/playwright-core/package.json"; do
  if [ -z "$need" ] || [ ! -e "$need" ]; then
    echo "SKIPPED: the report test needs chromium, node and playwright-core (missing: ${need:-node});"
    echo "         run scripts/install_dependencies.sh (it runs npm install in tests/report)"
    exit 77
  fi
done
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
fail=0
check() { # description, condition...
  local what="$1"; shift
  if "$@"; then echo "ok: $what"; else echo "FAILED: $what"; fail=1; fi
}
opts=(--kernel eulerian --lambda1 0.6:2.2:9 --lambda2 0.6:2.2:9 --k-samples 6)
"$mfstab" map "${opts[@]}" --output m.csv > map.txt 2>&1
check "the map is computed" test $? -eq 0 || cat map.txt
"$mfstab" report m.csv --output report.html --branch-states 25 --points-per-leg 8 > report.txt 2>&1
check "mfstab report exits 0" test $? -eq 0 || cat report.txt
check "the page has no external script, style or image" \
  test -z "$(grep -Eo '(src|href)="(https?:)?//[^"]*"' report.html)"
# state (i1, i2) = (6, 2): lambda = (1.8, 1.0), a stride-2 state, so its own branches are embedded
node "$here/test_report.js" report.html 6 2 "$logdir/report_screenshot.png" > page.json 2> node.err
check "chromium opened the page, hovered and clicked a state" test $? -eq 0 || cat node.err
echo "screenshot: $logdir/report_screenshot.png"
"$mfstab" point --kernel eulerian --lambda1 1.8 --lambda2 1.0 --points-per-leg 8 --output b.csv > point.txt
/usr/bin/python3 - page.json m.csv b.csv <<'PY' || fail=1
import csv, json, sys
page = json.load(open(sys.argv[1]))
rows = list(csv.DictReader(open(sys.argv[2])))
branches = list(csv.DictReader(open(sys.argv[3])))
row = rows[2 * 9 + 6]
ok = True
def check(what, cond):
    global ok
    print(("ok: " if cond else "FAILED: ") + what)
    ok = ok and cond
def near(a, b):
    return abs(a - b) <= 1e-9 * max(abs(a), abs(b), 1e-300)
check("no script errors on the page (%s)" % page["errors"], not page["errors"])
check("no request left the file (%s)" % page["requests"], not page["requests"])
check("the map has its 81 states", page["states"] == 81)
check("the tooltip is shown on hover", page["tooltip_visible"])
check("the tooltip names the state's verdict (%s)" % row["verdict"], "verdict: " + row["verdict"] in page["tooltip"])
g = float(row["growth_rate"])
check("the tooltip shows its growth rate (%s, the CSV's %s)" % (page["tooltip_growth"], g),
      near(page["tooltip_growth"], g) and "growth rate Im omega = " in page["tooltip"])
check("two branches drawn", page["polylines"] == 2)
check("the branch plot is the state clicked (1.8, 1.0)", near(page["l1"], 1.8) and near(page["l2"], 1.0))
check("33 samples along the path (8 per leg)", page["points"] == len(branches) == 33)
m1 = min(float(b["omega2_1"]) for b in branches)
m2 = min(float(b["omega2_2"]) for b in branches)
gr = max(float(b["growth_rate"]) for b in branches)
check("min Re omega^2 of branch 1 is mfstab point's (%s, %s)" % (page["min1"], m1), near(page["min1"], m1))
check("min Re omega^2 of branch 2 is mfstab point's (%s, %s)" % (page["min2"], m2), near(page["min2"], m2))
check("the max growth rate is mfstab point's (%s, %s)" % (page["growth"], gr), near(page["growth"], gr))
check("the Eulerian state (1.8, 1.0) is unstable: a branch below zero", m1 < 0 and gr > 0)
sys.exit(0 if ok else 1)
PY
exit $fail
