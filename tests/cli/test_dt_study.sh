#!/usr/bin/env bash
# mfstab dt-study in full (slow: about a minute on two cores): every row with a predicted critical
# step blows up within 3 % of it, the tension row of the rate form has none and its probe run blows
# up, and the rows equal the committed docs/validation/data/critical_steps.json (the same seeds
# and code give the same steps: only the seconds may differ).
set -u
mfstab="$1"
root="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$mfstab" dt-study --output "$work/rows.json" > "$work/out.txt" || { cat "$work/out.txt"; exit 1; }
/usr/bin/python3 - "$work/rows.json" "$root/docs/validation/data/critical_steps.json" <<'PY'
import json, sys
new, old = (json.load(open(f))["study"] for f in sys.argv[1:3])
assert new["search"] == old["search"], (new["search"], old["search"])
assert len(new["rows"]) == len(old["rows"]) == 7
for r, o in zip(new["rows"], old["rows"]):
    what = f'{r["scheme"]} {r["state"]} ({r["F11"]}, {r["F22"]})'
    if r["stable_step_predicted"]:
        assert r["bracketed"], what
        assert abs(r["relative_difference"]) <= 0.03, what
        assert abs(r["relative_difference_zone"]) <= 0.03, what
    else:
        assert r["probe_blew_up"], what
    for k, v in r.items():
        if k == "seconds":
            continue
        if isinstance(v, float):
            assert abs(v - o[k]) <= 1e-9 * max(abs(v), 1e-300), (what, k, v, o[k])
        else:
            assert v == o[k], (what, k, v, o[k])
    print("ok:", what)
PY
