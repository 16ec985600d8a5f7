#!/usr/bin/env bash
# Runs the unchanged OSMesa program on Mesa, then with FixedGL in place by
# LD_LIBRARY_PATH and by LD_PRELOAD, and requires identical output bytes and
# that FixedGL really was the library in use.
set -euo pipefail
program=$1 build_dir=$2 fixedgl=$3 work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

run() {  # run NAME ENV... : the program's output file, and its vendor line
  local name=$1; shift
  env "$@" "$program" "$work/$name.bin" > "$work/$name.txt"
}

run mesa
run library_path LD_LIBRARY_PATH="$build_dir"
run preload LD_PRELOAD="$fixedgl"

grep -q "vendor: FixedGL" "$work/library_path.txt" || { echo "LD_LIBRARY_PATH did not load FixedGL"; exit 1; }
grep -q "vendor: FixedGL" "$work/preload.txt" || { echo "LD_PRELOAD did not load FixedGL"; exit 1; }
grep -q "vendor: FixedGL" "$work/mesa.txt" && { echo "the reference run used FixedGL"; exit 1; }
cmp "$work/mesa.bin" "$work/library_path.bin"
cmp "$work/mesa.bin" "$work/preload.bin"
echo "drop-in: identical colour and depth bytes via LD_LIBRARY_PATH and LD_PRELOAD"
