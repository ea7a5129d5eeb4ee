#!/usr/bin/env bash
# mfstab point's critical time step (issue 25 item 5) and mfstab dt-study's bad input. Checks that
# the default (Xiao-Yang) path prints dt_crit = 2 / omega_max with omega_max the record's own; that
# --dt prints "uses N %" equal to 100 dt / dt_crit of the record; that a growing state says no dt
# is stable; that bad values (--dt <= 0, --set without --scheme, a parameter the scheme lacks,
# dt-study's --steps and --resolution out of range) exit 2 naming the value and what is allowed,
# and write no file.
set -u
mfstab="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail=0
check() { # check <what> <command...>: the command must succeed
  local what="$1"; shift
  if "$@"; then echo "ok: $what"; else echo "FAILED: $what"; fail=1; fi
}
refused() { # refused <what> <pattern> <file that must not exist> <command...>: exit 2, message
  local what="$1" pattern="$2" file="$3"; shift 3
  "$@" > "$work/out.txt" 2> "$work/err.txt"
  local rc=$?
  if [ "$rc" -eq 2 ] && grep -q -- "$pattern" "$work/err.txt" && [ ! -e "$file" ]; then
    echo "ok: $what"
  else
    echo "FAILED: $what (exit $rc: $(cat "$work/err.txt"))"; fail=1
  fi
}
py=/usr/bin/python3

"$mfstab" point --lambda1 1.1 --dt 1e-6 --output "$work/p.csv" > "$work/p.txt"
check "default path: dt_crit = 2 / omega_max, and --dt's share of it" \
  $py - "$work/p.txt" "$work/p.csv.json" <<'PY'
import json, re, sys
text, j = open(sys.argv[1]).read(), json.load(open(sys.argv[2]))["time_step"]
m = re.search(r"2/omega_max = ([0-9.e+-]+) s \(omega_max = ([0-9.e+-]+) rad/s", text)
assert m, text
assert abs(float(m.group(1)) * float(m.group(2)) - 2) < 1e-9, m.groups()
assert abs(j["critical_dt_s"] * j["omega_max_rad_per_s"] - 2) < 1e-12, j
u = re.search(r"uses ([0-9.e+-]+) % of the critical step", text)
assert u, text
assert abs(float(u.group(1)) - 100 * j["dt_s"] / j["critical_dt_s"]) < 1e-5 * float(u.group(1))
assert abs(j["dt_over_critical"] - j["dt_s"] / j["critical_dt_s"]) < 1e-12
PY

"$mfstab" point --lambda1 2.2 --lambda2 1.4 --dt 1e-7 > "$work/u.txt"
check "a growing state: no dt is stable" grep -q "no time step is stable" "$work/u.txt"

refused "--dt 0 exits 2 naming it" "--dt = 0 s: allowed > 0" "$work/a.csv" \
  "$mfstab" point --dt 0 --output "$work/a.csv"
refused "--dt -1e-6 with --scheme exits 2" "--dt = -1e-06 s: allowed > 0" "$work/b.json" \
  "$mfstab" point --scheme pysph-elastic --dt -1e-6 --output "$work/b.json"
refused "--set without --scheme exits 2" "allowed only with --scheme" "$work/c.csv" \
  "$mfstab" point --set dt=1e-6 --output "$work/c.csv"
refused "a parameter the scheme lacks exits 2 listing the allowed" "has no parameter 's_fact'; allowed E" \
  "$work/d.json" "$mfstab" point --scheme pysph-elastic --set s_fact=0.1 --output "$work/d.json"
refused "dt-study --steps 5 exits 2" "steps = 5: allowed >= 10" "$work/e.json" \
  "$mfstab" dt-study --steps 5 --output "$work/e.json"
refused "dt-study --resolution 0.5 exits 2" "resolution = 0.5: allowed (0, 0.1]" "$work/f.json" \
  "$mfstab" dt-study --resolution 0.5 --output "$work/f.json"
exit $fail
