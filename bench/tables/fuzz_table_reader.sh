#!/usr/bin/env bash
# Builds the libFuzzer target of the planner's table reader with clang
# (ASan + UBSan) and runs it for a fixed number of executions, seeded with
# small valid tables. Usage: bench/tables/fuzz_table_reader.sh [RUNS] [BUILD_DIR]
# Exit status 0: no crash, no sanitizer report, no unexpected exception.
set -euo pipefail
runs="${1:-200000}"
root="$(cd "$(dirname "$0")/../.." && pwd)"
out="${2:-$root/build/fuzz}"
if ! command -v clang++ >/dev/null 2>&1; then
  echo "fuzz_table_reader: clang++ not found; the libFuzzer target needs clang" >&2
  exit 1
fi
mkdir -p "$out/corpus"
clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -DACTSEE_VERSION='"fuzz"' -I"$root" \
  "$root/bench/tables/table_reader_fuzzer.cc" "$root/planner/table_reader.cc" \
  "$root/planner/observation_table.cc" -o "$out/table_reader_fuzzer"
# Seeds: tables written by the real writer when the actsee binary is built.
actsee="$root/build/default/apps/actsee"
if [[ -x "$actsee" ]]; then
  "$actsee" tables synthetic --out "$out/corpus/synthetic.ptab" >/dev/null
fi
"$out/table_reader_fuzzer" -runs="$runs" -max_len=20000 -seed=1 "$out/corpus"
