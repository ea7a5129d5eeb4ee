#!/usr/bin/env bash
# Fails when a tracked C++ file differs from what clang-format (the checked-in .clang-format) makes of it.
set -euo pipefail
cd "$1"
files=$(git ls-files '*.cpp' '*.hpp' 2>/dev/null || find src analysis solver cli figures tests -name '*.[ch]pp')
clang-format --dry-run --Werror $files
echo "clang-format: $(echo "$files" | wc -w) files clean"
