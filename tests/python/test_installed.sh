#!/usr/bin/env bash
# The installed Python module: `cmake --install` of a built tree into a temporary prefix, then
# `import mfstab` from the prefix's site folder (nothing of the build tree on PYTHONPATH), one
# point compared with the installed mfstab program's verdict.
#   bash tests/python/test_installed.sh build /usr/bin/python3 lib/python3.11/site-packages
set -u
build="$(cd "$1" && pwd)"
python="$2"
site="$3"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
fail=0
check() { # description, condition...
  local what="$1"; shift
  if "$@"; then echo "ok: $what"; else echo "FAILED: $what"; fail=1; return 1; fi
}
cmake --install "$build" --prefix "$prefix" > "$work/install.log" 2>&1
check "cmake --install into a temporary prefix exits 0" test $? -eq 0 || sed 's/^/    /' "$work/install.log"
check "the module is in the prefix's site folder" test -n "$(ls "$prefix/$site"/mfstab*.so 2>/dev/null)"
# for the default prefix /usr/local, the install folder is one this Python searches
if [ "$("$python" -c 'import sysconfig; print(sysconfig.get_default_scheme())')" = posix_local ]; then
  check "/usr/local/$site is on $python's sys.path (no PYTHONPATH needed after sudo cmake --install)" \
    "$python" -c "import sys; sys.exit(0 if '/usr/local/$site' in sys.path else 1)"
fi
cd "$work" # no mfstab folder or module beside the script
PYTHONPATH="$prefix/$site" "$python" -c \
  "import mfstab; print(mfstab.point(kernel='eulerian', lambda1=1.1, lambda2=1.0))" \
  > "$work/point.txt" 2> "$work/point.err"
check "python3 -c 'import mfstab; print(mfstab.point(...))' from the prefix exits 0" test $? -eq 0 ||
  sed 's/^/    /' "$work/point.err"
check "the module was imported from the prefix" test "$(PYTHONPATH="$prefix/$site" "$python" -c \
  'import mfstab, os; print(os.path.dirname(mfstab.__file__))')" = "$prefix/$site"
"$prefix/bin/mfstab" point --kernel eulerian --lambda1 1.1 --lambda2 1.0 > "$work/cli.txt"
verdict="$(sed -n 's/^verdict: //p' "$work/cli.txt")"
check "the installed program's verdict ($verdict) is the module's" \
  grep -qF "'verdict': '$verdict'" "$work/point.txt"
exit $fail
