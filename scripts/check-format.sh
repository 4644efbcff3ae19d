#!/usr/bin/env bash
# Every C++ file of the repository is clang-format clean (the repository's .clang-format,
# Debian's clang-format 14). Lists the files that are not and exits 1; run `clang-format -i FILE`.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bad=0
while IFS= read -r f; do
  if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then
    echo "not clang-format clean: $f"
    bad=1
  fi
done < <(git ls-files '*.cpp' '*.h' 2>/dev/null || find . -name '*.cpp' -o -name '*.h' | grep -v -e '^./build' -e '^./.tools')
exit "$bad"
