#!/usr/bin/env bash
# Keeps every C++ file of the tree (libraries, apps, benchmarks, tests) at
# most 600 lines, so that a file stays something a reader takes in whole;
# a file that grows past it is split along a line a reader understands
# (e.g. planner/object_search.cc, _moves.cc, _step.cc). Usage:
# file_length_check.sh SOURCE_DIR [MAX_LINES]. Exit 0: every file within
# the limit; 1: the files over it, listed with their length.
set -euo pipefail
source_dir="$1"
max_lines="${2:-600}"
cd "$source_dir"
mapfile -t files < <(find . \( -path ./.git -o -path './build*' \) -prune -o \
                          -type f \( -name '*.cc' -o -name '*.h' \) -print | sort)
long=$(awk -v max="$max_lines" 'FNR == 1 && NR > 1 && n > max { print prev ": " n " lines" }
                                { prev = FILENAME; n = FNR }
                                END { if (n > max) print prev ": " n " lines" }' "${files[@]}")
if [[ -n "$long" ]]; then
  echo "$long" | sed "s|^\./||; s|^|file_length_check: |; s|\$| (at most $max_lines: split it)|"
  exit 1
fi
echo "file_length_check: ${#files[@]} C++ files within $max_lines lines"
