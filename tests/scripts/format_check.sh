#!/usr/bin/env bash
# Keeps the tree as clang-format leaves it (.clang-format: Google style, 100
# columns) and every C++ line within 100 columns, so that a formatting change
# never hides inside a change of code. Usage: format_check.sh SOURCE_DIR
# Exit 0: clean; 1: files listed that need `clang-format -i`; 77: skipped
# (the clang-format on PATH is not the major version the tree is formatted
# with, whose output could differ).
set -euo pipefail
source_dir="$1"
expected_major=14

if ! command -v clang-format >/dev/null; then
  echo "format_check: clang-format is not installed (scripts/install-deps installs it)" >&2
  exit 1
fi
major=$(clang-format --version | sed -n 's/.*version \([0-9]*\)\..*/\1/p')
if [[ "$major" != "$expected_major" ]]; then
  echo "format_check: skipped: clang-format $major on PATH, the tree is formatted with $expected_major"
  exit 77
fi

cd "$source_dir"
mapfile -t files < <(find . \( -path ./.git -o -path './build*' \) -prune -o \
                          -type f \( -name '*.cc' -o -name '*.h' \) -print | sort)
status=0
# One clang-format for every file; its warnings name each file that differs.
if ! report=$(clang-format --dry-run -Werror "${files[@]}" 2>&1); then
  echo "$report" | sed -n 's|^\./\([^:]*\):[0-9]*:[0-9]*: error:.*|\1|p' | sort -u |
    sed 's|.*|format_check: &: not clang-format clean (run: clang-format -i &)|'
  status=1
fi
long=$(awk 'length($0) > 100 { print FILENAME ":" FNR ": " length($0) " columns" }' "${files[@]}")
if [[ -n "$long" ]]; then
  echo "$long" | sed 's|^\./||; s|^|format_check: |'
  status=1
fi
[[ $status -eq 0 ]] && echo "format_check: ${#files[@]} C++ files clean"
exit $status
