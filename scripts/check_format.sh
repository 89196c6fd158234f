#!/usr/bin/env bash
# Fails (and lists the files) where a C++ file of the tree differs from what
# clang-format makes of it with the tree's own .clang-format. Run by the test
# suite (test 'format'); fix with: bash scripts/check_format.sh --fix
set -euo pipefail
cd "$(dirname "$0")/.."
files=$(git ls-files '*.h' '*.cc' 2>/dev/null || find include source tests benchmarks examples -name '*.h' -o -name '*.cc')
if [ "${1:-}" = "--fix" ]; then
  clang-format -i $files
  exit 0
fi
bad=""
for f in $files; do
  if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then
    bad="$bad $f"
  fi
done
if [ -n "$bad" ]; then
  echo "not formatted with .clang-format (run: bash scripts/check_format.sh --fix):"
  for f in $bad; do echo "  $f"; done
  exit 1
fi
echo "all $(echo $files | wc -w) C++ files formatted"
