#!/usr/bin/env bash
# Usage errors of mfstab and mfstab-mpi: every one exits 2 (not CLI11's own 104-115), names what was
# not understood and, for a typo, the nearest known subcommand or option ("did you mean").
#   bash tests/cli/test_usage_errors.sh build/cli/mfstab build/cli/mfstab-mpi
set -u
mfstab="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
mpi="$(cd "$(dirname "$2")" && pwd)/$(basename "$2")"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
fail=0
check() { # description, condition...
  local what="$1"; shift
  if "$@"; then echo "ok: $what"; else echo "FAILED: $what"; fail=1; fi
}
usage_error() { # description, expected stderr text, program and arguments...
  local what="$1" text="$2"; shift 2
  "$@" > out.txt 2> err.txt
  local rc=$?
  check "$what exits 2 (got $rc)" test "$rc" -eq 2
  check "$what says: $text" grep -qF -- "$text" err.txt
  grep -qF -- "$text" err.txt || sed 's/^/    stderr: /' err.txt
  check "$what writes nothing on stdout" test ! -s out.txt
}

usage_error "no subcommand" "a subcommand is required: one of map, merge" "$mfstab"
usage_error "a misspelt subcommand" "unknown subcommand 'mapp' (did you mean 'map'?)" "$mfstab" mapp
usage_error "an unknown word" "unknown subcommand 'colour'; the subcommands are map" "$mfstab" colour
check "an unknown word gets no guess" test -z "$(grep "did you mean" err.txt)"
usage_error "a misspelt option" "mfstab map: error: unknown option '--kernal' (did you mean '--kernel'?)" \
  "$mfstab" map --kernal eulerian --output m.csv
check "no output after a misspelt option" test ! -e m.csv
usage_error "a misspelt option with =" "unknown option '--lambda' (did you mean '--lambda1'?)" \
  "$mfstab" point --lambda=1.1
usage_error "a misspelt --set" "mfstab run: error: unknown option '--sett' (did you mean '--set'?)" \
  "$mfstab" run scene.toml --sett state.lambda1=1.2
usage_error "an option of another subcommand" "mfstab exact: error: unknown option '--kernel'" \
  "$mfstab" exact --kernel eulerian --output e.csv
usage_error "an extra argument (CLI11's 109)" "mfstab point: error: unexpected argument 'extra'" \
  "$mfstab" point --lambda1 1.1 extra
usage_error "a missing argument (CLI11's 106)" "mfstab run: error: scene is required" "$mfstab" run
usage_error "a value CLI11 cannot convert" "mfstab map: error: Could not convert: --threads = many" \
  "$mfstab" map --threads many --output m.csv
usage_error "a misspelt top-level flag" "unknown option '--versoin' (did you mean '--version'?)" \
  "$mfstab" --versoin
check "still no output file" test ! -e m.csv

for args in "--help" "map --help" "--version"; do
  # shellcheck disable=SC2086
  "$mfstab" $args > out.txt 2>&1
  check "mfstab $args exits 0" test $? -eq 0
done

# mfstab-mpi: one process is enough to parse (rank 0 reports)
if command -v mpirun > /dev/null; then
  mpirun --allow-run-as-root --oversubscribe -np 1 "$mpi" map --kernal eulerian --output m.csv \
    > out.txt 2> err.txt
  check "mfstab-mpi: a misspelt option exits 2" test $? -eq 2
  check "mfstab-mpi: the option and the guess are named" \
    grep -qF "mfstab-mpi map: error: unknown option '--kernal' (did you mean '--kernel'?)" err.txt
fi
exit $fail
