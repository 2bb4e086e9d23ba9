#!/usr/bin/env bash
# The C++ sources follow .clang-format (Google style, 100 columns): a CTest test
# (Style.ClangFormat) runs this; `tools/format_check.sh --fix` reformats in place.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
cd "$here"
command -v clang-format >/dev/null || { echo "format_check: clang-format not installed (tools/setup.sh installs it)" >&2; exit 1; }
mapfile -t files < <(find src include tests fuzz bench python/src -name '*.cpp' -o -name '*.hpp' | sort)
if [ "${1:-}" = --fix ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
# One clang-format call; its diagnostics name each file and line that differs.
if ! clang-format --dry-run --Werror "${files[@]}"; then
  echo "format_check: not clang-formatted (run tools/format_check.sh --fix)" >&2
  exit 1
fi
echo "format_check: ${#files[@]} files clang-formatted"
