#!/usr/bin/env bash
# Keeps ARCHITECTURE.md true:
#  (1) every function its equation table names exists in the file named;
#  (2) the rooms depend only downwards, by their includes and by their CMake links:
#        src/ (core)   <- analysis/, solver/     (analysis and solver never on each other)
#        diagnostics/  -> analysis, solver, src
#        applications/ -> diagnostics, analysis, solver, src (and figures/ for its studies)
#        cli/, python/ on top; no library includes a header of cli/ or python/;
#  (3) no header path is shipped by two rooms (an include would be ambiguous);
#  (4) no shell anywhere: no std::system or popen in the code (io/process.hpp starts programs);
#  (5) no source file over 400 lines, but those listed below (other work of issue 27 splits them).
set -euo pipefail
cd "$1"
fail=0
rows=0
# (1) table rows end in: | `function` | `file` |
while IFS=$'\t' read -r fn file; do
  rows=$((rows + 1))
  if [ ! -f "$file" ]; then
    echo "ARCHITECTURE.md names $file, which does not exist"; fail=1; continue
  fi
  if ! grep -Eq "(^|[^A-Za-z0-9_])${fn}[[:space:]]*\(" "$file"; then
    echo "ARCHITECTURE.md: no function $fn in $file"; fail=1
  fi
done < <(sed -nE 's/^\|.*\| `([A-Za-z_][A-Za-z0-9_:]*)` \| `([^`]+)` \|$/\1\t\2/p' ARCHITECTURE.md)
if [ "$rows" -lt 10 ]; then
  echo "ARCHITECTURE.md: expected the equation table, found $rows rows"; fail=1
fi

# (2) rooms, the folders holding their mfstab/ headers, and whom each may use
declare -A folders=(
  [src]="src/mfstab"
  [analysis]="analysis/mfstab"
  [solver]="solver/mfstab"
  [diagnostics]="diagnostics/mfstab"
  [applications]="applications/mfstab applications/taylor_bar/mfstab applications/nanoplate/mfstab applications/bridging/mfstab"
)
declare -A allowed=(
  [src]=""
  [analysis]="src"
  [solver]="src"
  [diagnostics]="src analysis solver"
  [applications]="src analysis solver diagnostics"
)
rooms="src analysis solver diagnostics applications"
# the include paths a room ships: mfstab/<path below its mfstab/ folder>
shipped() {
  for d in ${folders[$1]}; do
    (cd "$d" && find . -name '*.hpp' | sed 's|^\./|mfstab/|')
  done | sort
}
sources() { for d in ${folders[$1]}; do echo "$d"; done; }
patterns=$(mktemp)
trap 'rm -f "$patterns"' EXIT
# the lines of `files` that include one of the headers listed in $patterns ("file:line")
includes_of() { grep -rnF -f "$patterns" "$@" 2> /dev/null || true; }
for room in $rooms; do
  libs=$(sources "$room")
  for other in $rooms; do
    [ "$other" = "$room" ] && continue
    case " ${allowed[$room]} " in *" $other "*) continue ;; esac
    shipped "$other" | sed 's/.*/#include "&"/' > "$patterns"
    hits=$(includes_of $libs)
    if [ -n "$hits" ]; then
      echo "$room/ includes headers of $other/: $room may use only: ${allowed[$room]:-nothing}"
      echo "$hits" | sed 's/^/    /'
      fail=1
    fi
  done
  # the front ends' headers (cli/, python/) and, but in the applications' studies, the figures'
  (cd cli && ls *.hpp *.hpp.in 2> /dev/null) | sed 's/\.in$//; s/.*/#include "&"/' > "$patterns"
  hits=$(includes_of $libs)
  [ -n "$hits" ] && { echo "$room/ includes headers of the CLI:"; echo "$hits" | sed 's/^/    /'; fail=1; }
  (cd figures && ls *.hpp) | sed 's/.*/#include "&"/' > "$patterns"
  hits=$(includes_of $libs | grep -vE '_(study|plots|records)[a-z_]*\.(cpp|hpp):' || true)
  [ -n "$hits" ] && { echo "$room/ includes the figures' headers outside a study:"; echo "$hits" | sed 's/^/    /'; fail=1; }
done
# CMake links: a room's CMakeLists.txt names only the libraries below it
declare -A library=([src]=core [analysis]=analysis [solver]=solver [diagnostics]=diagnostics
                    [applications]=applications)
for room in $rooms; do
  for other in $rooms; do
    [ "$other" = "$room" ] && continue
    case " ${allowed[$room]} " in *" $other "*) continue ;; esac
    if grep -Eq "mfstab(::|_)${library[$other]}([^A-Za-z_]|$)" "$room/CMakeLists.txt"; then
      echo "$room/CMakeLists.txt links mfstab::${library[$other]}: $room may use only: ${allowed[$room]:-nothing}"
      fail=1
    fi
  done
  if grep -Eq 'mfstab_cli|mfstab_python' "$room/CMakeLists.txt"; then
    echo "$room/CMakeLists.txt links a front end (mfstab_cli or the Python module)"; fail=1
  fi
done

# (3) one owner per include path
dups=$(for room in $rooms; do shipped "$room"; done | sort | uniq -d)
if [ -n "$dups" ]; then
  echo "header paths shipped by two rooms:"; echo "$dups" | sed 's/^/    /'; fail=1
fi

# (4) no shell
code="src analysis solver diagnostics applications cli python figures"
if grep -rnE 'std::system *\(|(^|[^A-Za-z_])popen *\(' $code --include='*.cpp' --include='*.hpp' \
  > /tmp/mfstab_arch_shell.$$; then
  echo "a shell is started (std::system, popen); use io/process.hpp:"
  sed 's/^/    /' /tmp/mfstab_arch_shell.$$; fail=1
fi
rm -f /tmp/mfstab_arch_shell.$$

# (5) no file over 400 lines (headers included)
files=$(git ls-files '*.cpp' '*.hpp' 2> /dev/null || find $code tests -name '*.[ch]pp')
while read -r n f; do
  [ "$f" = total ] && continue
  [ "$n" -le 400 ] || { echo "$f: $n lines (at most 400)"; fail=1; }
done < <(echo "$files" | xargs wc -l 2> /dev/null)

[ "$fail" -eq 0 ] &&
  echo "architecture: $rows equation functions found; rooms depend only downwards; no shell; files short"
exit "$fail"
