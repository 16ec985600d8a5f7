#!/usr/bin/env bash
# The freeglut program on FixedGL and on Mesa's OSMesa behind the same GLX
# layer (build/mesa-glx): captured frames compared pixel by pixel. Lit solid
# shapes, double- and single-buffered, and bitmap text (glutBitmapString:
# glRasterPos + glBitmap) must match exactly.
set -euo pipefail
build_dir=$1 program=$2 ppm_diff=$3 work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

capture() {  # capture NAME LIBDIR ARGS...
  local name=$1 libdir=$2
  shift 2
  mkdir -p "$work/$name"
  FIXEDGL_CAPTURE="$work/$name" LD_LIBRARY_PATH="$libdir" "$program" --frames 4 "$@" \
    2>"$work/$name.log" >/dev/null
}

compare() {  # compare LABEL DIFF-OPTIONS ARGS...
  local label=$1 opts=$2
  shift 2
  capture "$label.fixedgl" "$build_dir" "$@"
  capture "$label.mesa" "$build_dir/mesa-glx" "$@"
  grep -q "GL_VENDOR FixedGL" "$work/$label.fixedgl.log" || { echo "FixedGL not in use"; exit 1; }
  grep -q "GL_VENDOR FixedGL" "$work/$label.mesa.log" && { echo "Mesa run used FixedGL"; exit 1; }
  # shellcheck disable=SC2086
  "$ppm_diff" $opts --label "$label" "$work/$label.fixedgl" "$work/$label.mesa"
}

compare shapes-double --expect-equal
compare shapes-single --expect-equal --single
compare shapes-text --expect-equal --text
