#!/usr/bin/env bash
# Checks every C++ source file of the repository against .clang-format (Debian's clang-format-14);
# --fix rewrites them in place instead. Run by .ci/run before the tests.
set -euo pipefail
cd "$(dirname "$0")/.."
format="$(command -v clang-format-14 || command -v clang-format || true)"
if [ -z "$format" ]; then
  bash scripts/setup.sh
  format="$(command -v clang-format-14)"
fi
mapfile -t files < <(git ls-files '*.cpp' '*.h' 2>/dev/null || find . -path ./build -prune -o \( -name '*.cpp' -o -name '*.h' \) -print)
if [ "${1:-}" = "--fix" ]; then
  "$format" -i "${files[@]}"
  echo "check-format: formatted ${#files[@]} files"
  exit 0
fi
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
if ! "$format" --dry-run --Werror "${files[@]}" 2> "$log"; then
  # One line per file that differs, then the hint.
  sed -n 's/^\([^ :]*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' "$log" | sort -u | head -20 >&2
  echo "check-format: these files differ from .clang-format (fix: bash scripts/check-format.sh --fix)" >&2
  exit 1
fi
echo "check-format: ${#files[@]} files follow .clang-format"
