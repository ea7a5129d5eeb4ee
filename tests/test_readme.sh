#!/usr/bin/env bash
# Every shell command in README.md and docs/**/*.md works as written, and prints what they show.
#
#   bash tests/test_readme.sh README.md build/cli      (ctest runs it as readme_commands)
#
# The Markdown files: the README given, then every docs/**/*.md beside it, in name order.
#
# What is a command: each logical line (a trailing backslash joins lines; blank lines and lines that
# are only a comment are not commands) of every fenced block opened with ```sh, ```bash or ```shell.
# Other fences (``` alone, ```toml, ...) are not shell and are not run.
#
# Opting out: a block is not run when the line directly before its opening fence is
#
#   <!-- readme-test: skip (reason) -->
#
# on a line of its own. The reason is required (it says why the block cannot run here, e.g. it
# installs packages or builds the project).
#
# Printed output: a plain ``` block whose line before its fence is
#
#   <!-- readme-test: output -->
#
# must be what the last command of the shell block before it printed on stdout: the same words, and
# numbers equal to 1e-6 relative (1e-9 absolute for round-off noise near zero). Any other line
# starting with `<!-- readme-test`, or a marker not directly followed by a fence, fails the test.
#
# How a command runs: `bash -e -o pipefail -c "<command>"` in a fresh temporary folder holding a
# copy of solver/scenes/ and analysis/meshes/, so relative paths in the README resolve and nothing is
# written to the checkout. The build's program folder is on PATH, so the README says `mfstab` and
# `mfstab-mpi` by name (the README says how to put them on PATH). It must exit 0.
#
# What is checked to exist: `mfstab` and `mfstab-mpi` are reached through a shim that logs each
# call's arguments, after the shell has expanded them; after the command, the files the README says
# that subcommand writes must exist (rules in expect_outputs below, one per subcommand; a subcommand
# without a rule fails the test, so a new one gets a rule).
#
# Smaller inputs: where a README command is the full-size run (the paper's grids), it is run with the
# literal substitutions below. Each must match at least one README command, or the test fails.
substitutions=(
  # the paper's 201 x 201 and 81 x 81 grids take 8 s on two free cores; the plots are the same code
  "mfstab figure1|mfstab figure1 --resolution 21 --eulerian-resolution 11"
)
set -u
readme="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
bindir="$(cd "$2" && pwd)"
src="$(dirname "$readme")"
for p in mfstab mfstab-mpi; do
  [ -x "$bindir/$p" ] || { echo "FAILED: no program $bindir/$p"; exit 1; }
done
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail=0

# --- extract the commands: one file per command (its Markdown file and line, then the command) ---
mkdir -p "$work/commands" "$work/expected"
extract() { # markdown file, its name in messages, the number of commands before it
  awk -v out="$work/commands" -v expected="$work/expected" -v name="$2" -v n="$3" '
  function bad(msg) { printf "FAILED: %s:%d: %s\n", name, NR, msg; status = 1 }
  BEGIN { inside = 0; shell = 0; skip = ""; pending = ""; pending_line = 0; status = 0
          output = 0; want = 0; writing = 0; last = 0 }
  {
    line = $0
    if (!inside) {
      if (line ~ /^[ \t]*```/) {
        inside = 1
        shell = (line ~ /^[ \t]*```(sh|bash|shell)[ \t]*$/)
        skip = pending; pending = ""
        want = output; output = 0
        if (want && (shell || line !~ /^[ \t]*```[ \t]*$/)) bad("an output marker must precede a plain ``` block")
        if (want && last <= 0) bad("an output block must follow a shell block that runs")
        writing = (want && last > 0)
        if (writing) { f = sprintf("%s/%03d", expected, last); printf "" > f }
        if (shell) last = (skip == "") ? -1 : 0
        else last = 0
        if (skip != "") printf "skipped block at %s:%d: %s\n", name, NR, skip
        next
      }
      if (pending != "" || output) bad("readme-test marker at line " pending_line " is not directly before a fence")
      pending = ""; output = 0
      if (line ~ /^[ \t]*<!--[ \t]*readme-test/) {
        pending_line = NR
        if (match(line, /^<!-- readme-test: skip \(.+\) -->$/)) pending = substr(line, 25, length(line) - 29)
        else if (line == "<!-- readme-test: output -->") output = 1
        else bad("malformed marker, expected <!-- readme-test: skip (reason) --> or <!-- readme-test: output -->")
      }
      next
    }
    if (line ~ /^[ \t]*```[ \t]*$/) {
      if (cont != "") bad("command ends with a backslash at the end of its block")
      if (writing) close(f)
      inside = 0; cont = ""; want = 0; writing = 0; next
    }
    if (want) { if (writing) print line > f; next }
    if (!shell || skip != "") next
    if (cont == "" && (line ~ /^[ \t]*$/ || line ~ /^[ \t]*#/)) next
    if (cont == "") start = NR
    if (line ~ /\\$/) { cont = cont substr(line, 1, length(line) - 1) " "; next }
    cmd = cont line; cont = ""
    n++; last = n
    c = sprintf("%s/%03d", out, n)
    printf "%s:%d\n%s\n", name, start, cmd > c
    close(c)
  }
  END { if (pending != "" || output) bad("readme-test marker at the end of the file"); exit status }
  ' "$1"
}
docs=()
[ -d "$src/docs" ] && mapfile -t docs < <(cd "$src" && find docs -name '*.md' | sort)
for md in "$(basename "$readme")" "${docs[@]}"; do
  extract "$src/$md" "$md" "$(ls "$work/commands" | wc -l)" || fail=1
done
count="$(ls "$work/commands" | wc -l)"
[ "$count" -gt 0 ] || { echo "FAILED: no shell commands found in $readme"; exit 1; }

# --- the shims: log the arguments, then run the real program -------------------------------------
mkdir -p "$work/shim" "$work/log" "$work/run"
for p in mfstab mfstab-mpi; do
  cat > "$work/shim/$p" <<EOF
#!/usr/bin/env bash
f="\$(mktemp "$work/log/call.XXXXXX")"
printf '%s\0' "$p" "\$PWD" "\$@" > "\$f"
exec "$bindir/$p" "\$@"
EOF
  chmod +x "$work/shim/$p"
done
export PATH="$work/shim:$PATH"

# --- what the README says each subcommand writes --------------------------------------------------
missing=()
expect() { # dir, path... : each must exist
  local dir="$1"; shift
  for p in "$@"; do
    case "$p" in /*) ;; *) p="$dir/$p" ;; esac
    compgen -G "$p" > /dev/null || missing+=("${p#"$work/run/"}")
  done
}
expect_outputs() { # program, cwd, arguments...
  local prog="$1" dir="$2"; shift 2
  local sub="${1:-}"; shift || true
  local output="" output_dir="figures" plot="" no_boundary=0 tile=0 scene="" run_output="" a
  while [ $# -gt 0 ]; do
    a="$1"; shift
    case "$a" in
      --help|-h|--dry-run|--preflight) return 0 ;;
      --output) output="${1:-}"; shift ;;
      --output=*) output="${a#--output=}" ;;
      --output-dir) output_dir="${1:-}"; shift ;;
      --output-dir=*) output_dir="${a#--output-dir=}" ;;
      --plot) plot="${1:-}"; shift ;;
      --plot=*) plot="${a#--plot=}" ;;
      --no-boundary) no_boundary=1 ;;
      --tile|--tile=*) tile=1 ;;
      --set) case "${1:-}" in run.output=*) run_output="${1#run.output=}" ;; esac; shift ;;
      -*) ;;
      *) [ -z "$scene" ] && scene="$a" ;;
    esac
  done
  output="${output%/}"
  case "$sub" in
    map|exact|merge) # <file>.csv, <stem>_boundary.csv (not for a tile), <file>.json
      expect "$dir" "$output" "$output.json"
      [ "$no_boundary" = 1 ] || [ "$tile" = 1 ] || expect "$dir" "${output%.csv}_boundary.csv"
      [ -z "$plot" ] || expect "$dir" "$plot.png" "$plot.svg" "${plot}_exact_boundary.csv" ;;
    point)
      [ -z "$output" ] || expect "$dir" "$output"
      [ -z "$plot" ] || expect "$dir" "$plot.png" "$plot.svg" ;;
    chain) ;; # prints only
    compare) # the table with --output, the overlay with --plot
      [ -z "$output" ] || expect "$dir" "$output"
      [ -z "$plot" ] || expect "$dir" "$plot.png" "$plot.svg" ;;
    report) expect "$dir" "$output" ;;
    figure1) expect "$dir" "$output_dir"/figure1{a,b}.{png,svg} ;;
    charts) expect "$dir" "$output_dir"/pareto_{boundary,solver}.{png,svg} ;;
    run) # the folder: --output, else run.output from --set or from the scene file
      [ -n "$output" ] || output="$run_output"
      [ -n "$output" ] || output="$(sed -n 's/^output *= *"\(.*\)".*/\1/p' "$dir/$scene" | head -1)"
      if grep -q '^kind *= *"chain"' "$dir/$scene"; then # the molecular chain: no VTK frames
        expect "$dir" "$output/summary.json" "$output/time_series.csv" "$output/snapshots.csv"
      elif grep -q '^kind *= *"nanoplate"' "$dir/$scene"; then # quasi-static: no time series
        expect "$dir" "$output/summary.json" "$output/energy.csv"
      else
        expect "$dir" "$output/summary.json" "$output/time_series.csv" "$output/particles.pvd"
      fi ;;
    bridging) # figure7|figure8|energy|spectrum|speed into --output-dir (default figures/bridging)
      [ "$output_dir" = figures ] && output_dir=figures/bridging
      case "$scene" in
        speed) expect "$dir" "$output_dir/data/speed.json" ;;
        energy) expect "$dir" "$output_dir"/energy.{png,svg} "$output_dir/paper_numbers.json" ;;
        *) expect "$dir" "$output_dir/$scene".{png,svg} ;;
      esac ;;
    modes) expect "$dir" "$output/modes.csv" "$output/modes.json" "$output/mode_*.vtu" ;;
    advise) expect "$dir" "$output_dir/advice.csv" "$output_dir/advice.json" "$output_dir/advice.png" ;;
    audit) # the run folder (the first argument) gains the audit's files; the picture at --plot
      expect "$dir" "$scene/audit.json" "$scene/audit.pvd" "$scene/audit_000000.vtu"
      [ -z "$plot" ] || expect "$dir" "$plot.png" "$plot.svg" ;;
    *) missing+=("(no rule in tests/test_readme.sh for '$prog $sub')") ;;
  esac
}

# --- printed output against an output block: the same words, numbers to 1e-6 ------------------
same_output() { # expected, printed
  /usr/bin/python3 - "$1" "$2" <<'PY'
import re, sys
number = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
want, got = (open(f).read().split("\n") for f in sys.argv[1:3])
want, got = [l.rstrip() for l in want if l.strip()], [l.rstrip() for l in got if l.strip()]
ok = len(want) == len(got)
for w, g in zip(want, got):
    same = number.sub("#", w) == number.sub("#", g) and all(
        abs(float(a) - float(b)) <= 1e-6 * max(abs(float(a)), abs(float(b))) + 1e-9
        for a, b in zip(number.findall(w), number.findall(g)))
    if not same:
        print(f"    shown:   {w}\n    printed: {g}")
        ok = False
if len(want) != len(got):
    print(f"    shown {len(want)} lines, printed {len(got)}")
sys.exit(0 if ok else 1)
PY
}

# --- run them ------------------------------------------------------------------------------------
(cd "$src" && cp -r --parents solver/scenes analysis/meshes "$work/run") || exit 1
used=()
t_all=$SECONDS
for f in "$work"/commands/*; do
  line="$(sed -n 1p "$f")" # file:line
  cmd="$(sed -n 2p "$f")"
  run="$cmd"
  for i in "${!substitutions[@]}"; do
    from="${substitutions[$i]%%|*}"
    to="${substitutions[$i]#*|}"
    if [[ "$run" == *"$from"* ]]; then
      run="${run//"$from"/"$to"}"
      used[$i]=1
    fi
  done
  rm -f "$work"/log/call.*
  t0=$SECONDS
  (cd "$work/run" && bash -e -o pipefail -c "$run") > "$work/out.txt" 2> "$work/err.txt"
  rc=$?
  missing=()
  calls=0
  for c in "$work"/log/call.*; do
    [ -e "$c" ] || continue
    calls=$((calls + 1))
    mapfile -d '' args < "$c"
    expect_outputs "${args[@]}"
  done
  what="$line: $cmd"
  [ "$run" = "$cmd" ] || what="$what  (run as: $run)"
  expected="$work/expected/$(basename "$f")"
  if [ "$rc" -ne 0 ]; then
    echo "FAILED (exit $rc): $what"
    cat "$work/out.txt" "$work/err.txt" | tail -n 20 | sed 's/^/    /'
    fail=1
  elif [ -e "$expected" ] && ! same_output "$expected" "$work/out.txt"; then
    echo "FAILED (printed other than the output block after it shows): $what"
    fail=1
  elif [ ${#missing[@]} -gt 0 ]; then
    echo "FAILED (not written: ${missing[*]}): $what"
    fail=1
  else
    echo "ok ($((SECONDS - t0)) s, $calls call(s)): $what"
  fi
done
for i in "${!substitutions[@]}"; do
  [ -n "${used[$i]:-}" ] || { echo "FAILED: substitution '${substitutions[$i]}' matches no README command"; fail=1; }
done
echo "$count commands of README.md and docs/ in $((SECONDS - t_all)) s"
exit $fail
