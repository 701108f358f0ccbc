#!/usr/bin/env bash
# Formats kinegen's C++ with clang-format (.clang-format at the top of the tree):
# runtime/, generator/, apps/, tests/, bench/, python/src/ and examples/; never
# generated/ (written by the generator) or tests/fuzz/corpus/.
#   tools/format.sh            format the files in place
#   tools/format.sh --check    change nothing; list the files that would change, exit 1 if any
# CLANG_FORMAT names the program (default: clang-format-14, else clang-format).
set -euo pipefail
cd "$(dirname "$0")/.."
tool=${CLANG_FORMAT:-$(command -v clang-format-14 || command -v clang-format || true)}
[ -n "$tool" ] || { echo "format: no clang-format (apt-get install clang-format-14)"; exit 2; }
mapfile -t files < <(git ls-files 'runtime/*.[ch]pp' 'generator/*.[ch]pp' 'apps/*.[ch]pp' 'tests/*.[ch]pp' 'bench/*.[ch]pp' \
  'python/src/*.[ch]pp' 'examples/*.[ch]pp' | grep -v '^tests/fuzz/corpus/')
if [ "${1:-}" = "--check" ]; then
  status=0
  for f in "${files[@]}"; do
    if ! "$tool" --style=file "$f" | cmp -s - "$f"; then echo "$f"; status=1; fi
  done
  exit $status
fi
printf '%s\n' "${files[@]}" | xargs -n 20 "$tool" -i --style=file
echo "format: ${#files[@]} files"
