#!/usr/bin/env bash
# glx_compare's cases on FixedGL and on Mesa's OSMesa behind the same GLX
# layer (build/mesa-glx): the readbacks of each case must be equal pixel for
# pixel. The buffers case runs double-buffered on FixedGL against its
# single-buffered --reference on Mesa (Mesa's OSMesa has one colour buffer);
# xfont's --reference lets Mesa 22.3.6 fail to compile empty bitmaps; accum's
# draws in single-buffer order too.
set -euo pipefail
build_dir=$1 program=$2 ppm_diff=$3 work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

run() {  # run NAME LIBDIR ARGS...
  local name=$1 libdir=$2
  shift 2
  mkdir -p "$work/$name"
  LD_LIBRARY_PATH="$libdir" "$program" "$1" "$work/$name" "${@:2}" 2>"$work/$name.log" || {
    cat "$work/$name.log"; exit 1; }
}

compare() {  # compare CASE [MESA-ARGS...]
  local case=$1
  shift
  run "$case.fixedgl" "$build_dir" "$case"
  run "$case.mesa" "$build_dir/mesa-glx" "$case" "$@"
  grep -q "GL_VENDOR FixedGL" "$work/$case.fixedgl.log" || { echo "FixedGL not in use"; exit 1; }
  grep -q "GL_VENDOR FixedGL" "$work/$case.mesa.log" && { echo "Mesa run used FixedGL"; exit 1; }
  "$ppm_diff" --expect-equal --label "$case" "$work/$case.fixedgl" "$work/$case.mesa"
}

# Every case but these needs the reference's allowances.
case "${4:-buffers}" in
  shared-lists|swap-thread) compare "$4" ;;
  *) compare "${4:-buffers}" --reference ;;
esac
