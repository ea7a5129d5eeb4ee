#!/usr/bin/env bash
# The programs mfstab starts (LAMMPS, Gmsh) see no shell (issue 31): a --work-dir or a mesh folder
# holding quotes, spaces, $ and newlines is a folder of that name, never a command; a program that
# is missing, fails or is killed is reported with how it ended and the last lines of its log.
# Skipped (77) without /usr/bin/lmp or gmsh.
set -u
mfstab="$(realpath "$1")"
here="$(cd "$(dirname "$0")" && pwd)"
scene="$here/../../solver/scenes/taylor_bar.toml"
[ -x /usr/bin/lmp ] && command -v gmsh > /dev/null ||
  { echo "skipped: needs /usr/bin/lmp (lammps) and gmsh"; exit 77; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
fail=0
check() { # description, condition...
  local what="$1"; shift
  if "$@"; then echo "ok: $what"; else echo "FAILED: $what"; fail=1; return 1; fi
}
show() { sed 's/^/    /' "$1"; }
run() { # exit code wanted, description, command...: stdout and stderr into out.txt
  local want="$1" what="$2"; shift 2
  "$@" > out.txt 2>&1
  local rc=$?
  check "$what (exit $rc, expected $want)" test "$rc" -eq "$want" || show out.txt
}

# the injection case of issue 31, for both commands that run LAMMPS
injection="w'; touch INJECTED; echo '"
run 0 "nanoplate-mm with --work-dir \"$injection\"" "$mfstab" nanoplate-mm --nx 8 --ny 8 --steps 1 \
  --work-dir "$injection" --output-dir mm
check "nanoplate-mm made no file INJECTED" test ! -e INJECTED
check "LAMMPS ran in the folder of that name" test -f "$injection/log.lammps"
run 0 "nanoplate with --work-dir \"$injection\"" "$mfstab" nanoplate --nx 12 --ny 14 --steps 1 \
  --particles 6 --stress-particles 6 --work-dir "$injection/2" --output-dir np
check "nanoplate made no file INJECTED" test ! -e INJECTED
# spaces, double quotes, $ and a newline in the work folder's name
odd=$'sp ace "dq" $HOME\nline2'
run 0 "nanoplate-mm with a work folder holding spaces, quotes, \$ and a newline" \
  "$mfstab" nanoplate-mm --nx 8 --ny 8 --steps 1 --work-dir "$odd" --output-dir mm2
check "its LAMMPS log is in that folder" test -f "$odd/log.lammps"

# LAMMPS killed by a signal, or failing: the signal or code in words, the logs quoted
printf '#!/bin/sh\necho "dying on purpose" >&2\nkill -KILL $$\n' > killed_lmp
printf '#!/bin/sh\necho "ERROR: on purpose" > log.lammps\nexit 1\n' > failing_lmp
chmod +x killed_lmp failing_lmp
run 1 "a LAMMPS killed by a signal is an error" "$mfstab" nanoplate-mm --nx 8 --ny 8 --steps 1 \
  --lmp "$work/killed_lmp" --work-dir k --output-dir mm3
check "the message says killed by signal 9 (SIGKILL)" grep -q "killed by signal 9 (SIGKILL)" out.txt
check "the message quotes its stderr" grep -q "dying on purpose" out.txt
run 1 "a failing LAMMPS is an error" "$mfstab" nanoplate-mm --nx 8 --ny 8 --steps 1 \
  --lmp "$work/failing_lmp" --work-dir f --output-dir mm4
check "the message says exited with code 1" grep -q "exited with code 1" out.txt
check "the message quotes log.lammps" grep -q "ERROR: on purpose" out.txt

# Gmsh: the Taylor bar's mesh generated into a cache folder of an odd name (the dry run builds it)
run 0 "the Taylor bar's mesh into a cache named with quotes, spaces, \$ and a newline" \
  "$mfstab" run "$scene" --dry-run --set 'mesh.cache="c a'"'"'c $x \"q\"\nhe"'
check "the mesh is in that folder" test -f "$work/c a'c \$x \"q\""$'\n'"he/taylor_bar_quarter_h1500um.msh"
run 2 "a Gmsh that does not exist is named (bad input)" "$mfstab" run "$scene" --dry-run \
  --set mesh.gmsh=no_such_gmsh --set mesh.cache=fresh
check "the message names mesh.gmsh and the missing program" \
  grep -q "mesh.gmsh = 'no_such_gmsh': cannot start 'no_such_gmsh': no such program on the PATH" out.txt
printf '#!/bin/sh\necho "gmsh broke on purpose" >&2\nexit 7\n' > failing_gmsh
chmod +x failing_gmsh
run 1 "a failing Gmsh is an error" "$mfstab" run "$scene" --dry-run \
  --set mesh.gmsh="\"$work/failing_gmsh\"" --set mesh.cache=fresh2
check "the message says exited with code 7 and quotes its output" \
  grep -q "exited with code 7" out.txt
check "... and quotes its output" grep -q "gmsh broke on purpose" out.txt
check "no partial mesh is left" test -z "$(find fresh2 -name '*.part*' 2> /dev/null)"
check "no file INJECTED anywhere" test -z "$(find . -name INJECTED)"
exit $fail
