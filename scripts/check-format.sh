#!/usr/bin/env bash
# Every C++ file of the repository is clang-format clean (the repository's .clang-format,
# Debian's clang-format 14). Lists the files that are not and exits 1; run `clang-format -i FILE`.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.h')
# one run over all files; file by file only to name the offenders
clang-format --dry-run --Werror "${files[@]}" >/dev/null 2>&1 && exit 0
for f in "${files[@]}"; do
  clang-format --dry-run --Werror "$f" >/dev/null 2>&1 || echo "not clang-format clean: $f"
done
exit 1
