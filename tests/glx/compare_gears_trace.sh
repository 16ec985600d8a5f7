#!/usr/bin/env bash
# glxgears animates with the clock, so its frames are compared through a
# trace: recorded once with apitrace on Mesa's OSMesa behind the GLX layer
# (build/mesa-glx), cut to its first frames, then replayed by glretrace on
# that Mesa shim and on FixedGL, snapshots compared frame by frame. Gears are
# filled polygons only: every frame must match.
set -euo pipefail
build_dir=$1 ppm_diff=$2 frames=${3:-30} work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

# The library a run really loaded, by ld.so's account.
loaded() {  # loaded LOG LIBDIR
  grep -q "calling init: $2/libGL.so.1" "$1" || { echo "libGL.so.1 of $2 not loaded"; exit 1; }
}

# glxgears itself, on each, for a second: its first frame has angle 0 (the
# animation starts from the first frame's time), the rest follow the clock.
direct() {  # direct LIBDIR NAME
  mkdir -p "$2"
  LD_DEBUG=files FIXEDGL_CAPTURE="$PWD/$2" LD_LIBRARY_PATH="$1" timeout -s INT 1 glxgears \
    >/dev/null 2>"$2.log" || true
  loaded "$2.log" "$1"
}
direct "$build_dir/mesa-glx" gears.mesa
direct "$build_dir" gears.fixedgl
echo "glxgears ran $(ls gears.fixedgl | wc -l) frames on FixedGL, $(ls gears.mesa | wc -l) on Mesa"
"$ppm_diff" --expect-equal --first 1 --label glxgears-first-frame gears.fixedgl gears.mesa

# glxgears has no frame limit: let it run until it has drawn enough frames.
LD_LIBRARY_PATH="$build_dir/mesa-glx" timeout -s INT 2 \
  apitrace trace -o full.trace glxgears >/dev/null 2>&1 || true
apitrace trim --frames="0-$((frames - 1))" -o gears.trace full.trace >/dev/null

# Snapshots (glretrace reads them with glReadPixels) and the presented frames.
replay() {  # replay LIBDIR NAME
  mkdir -p "$2.presented"
  LD_DEBUG=files FIXEDGL_CAPTURE="$PWD/$2.presented" LD_LIBRARY_PATH="$1" \
    glretrace -s - gears.trace >"$2.pnm" 2>"$2.log"
  loaded "$2.log" "$1"
}
replay "$build_dir/mesa-glx" mesa
replay "$build_dir" fixedgl
"$ppm_diff" --expect-equal --label glxgears-retrace-snapshot fixedgl.pnm mesa.pnm
"$ppm_diff" --expect-equal --label glxgears-retrace-presented fixedgl.presented mesa.presented
