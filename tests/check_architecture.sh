#!/usr/bin/env bash
# Keeps ARCHITECTURE.md true: (1) every function its equation table names exists in the file named,
# (2) analysis/ and solver/ depend on src/ only, never on each other (includes and CMake links).
set -euo pipefail
cd "$1"
fail=0
rows=0
# table rows end in: | `function` | `file` |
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
# headers of one room included from the other
headers() { find "$1" -name '*.hpp' -printf '%f\n'; }
check_includes() { # room, other room
  for h in $(headers "$2/mfstab"); do
    if grep -rlq "#include \"mfstab/$h\"" "$1"; then
      echo "$1/ includes $2/mfstab/$h: $1 and $2 must not depend on each other"
      grep -rl "#include \"mfstab/$h\"" "$1"
      fail=1
    fi
  done
}
check_includes solver analysis
check_includes analysis solver
if grep -Eq 'mfstab(::|_)analysis' solver/CMakeLists.txt; then
  echo "solver/CMakeLists.txt links the analysis library"; fail=1
fi
if grep -Eq 'mfstab(::|_)solver' analysis/CMakeLists.txt; then
  echo "analysis/CMakeLists.txt links the solver library"; fail=1
fi
[ "$fail" -eq 0 ] && echo "architecture: $rows equation functions found; analysis and solver apart"
exit "$fail"
