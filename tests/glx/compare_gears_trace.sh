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

# Under an ASan build the libraries need the ASan runtime loaded first: the
# programs (glxgears, apitrace's wrapper, glretrace) are not instrumented.
asan=$(ldd "$build_dir/libGL.so.1" | awk '/libasan/ {print $3}')
if [ -n "$asan" ]; then export LD_PRELOAD="$asan${LD_PRELOAD:+:$LD_PRELOAD}"; fi

# Runs a command with ld.so's account of what it loads kept in NAME.ld.*,
# then requires that LIBDIR's libGL.so.1 was the one.
traced() {  # traced NAME LIBDIR COMMAND...
  local name=$1 libdir=$2
  shift 2
  LD_DEBUG=files LD_DEBUG_OUTPUT="$PWD/$name.ld" LD_LIBRARY_PATH="$libdir" "$@" || true
  cat "$name".ld.* | grep -q "calling init: $libdir/libGL.so.1" ||
    { echo "$name: libGL.so.1 of $libdir not loaded"; exit 1; }
}

# glxgears itself, on each, for a second: its first frame has angle 0 (the
# animation starts from the first frame's time), the rest follow the clock.
# (Longer when a loaded machine showed no frame in time.)
direct() {  # direct LIBDIR NAME
  local seconds
  for seconds in 1 3 6; do
    rm -rf "$2" && mkdir -p "$2"
    FIXEDGL_CAPTURE="$PWD/$2" traced "$2" "$1" timeout -s INT "$seconds" glxgears >/dev/null
    [ -e "$2/frame_00000.ppm" ] && return 0
  done
  echo "$2: glxgears showed no frame"
  exit 1
}
direct "$build_dir/mesa-glx" gears.mesa
direct "$build_dir" gears.fixedgl
echo "glxgears ran $(ls gears.fixedgl | wc -l) frames on FixedGL, $(ls gears.mesa | wc -l) on Mesa"
"$ppm_diff" --expect-equal --label glxgears-first-frame gears.fixedgl/frame_00000.ppm \
  gears.mesa/frame_00000.ppm

# glxgears has no frame limit: let it run until it has drawn enough frames
# (longer when a loaded machine gave too few; apitrace flushes on SIGINT).
swaps() { apitrace dump --calls=0- "$1" 2>/dev/null | grep -c glXSwapBuffers || true; }
for seconds in 2 4 8; do
  rm -f full.trace
  LD_LIBRARY_PATH="$build_dir/mesa-glx" timeout -s INT "$seconds" \
    apitrace trace -o full.trace glxgears >/dev/null 2>&1 || true
  [ -s full.trace ] && [ "$(swaps full.trace)" -gt "$frames" ] && break
done
apitrace trim --frames="0-$((frames - 1))" -o gears.trace full.trace >/dev/null 2>&1

# Snapshots (glretrace reads them with glReadPixels) and the presented frames.
replay() {  # replay LIBDIR NAME
  mkdir -p "$2.presented"
  FIXEDGL_CAPTURE="$PWD/$2.presented" traced "$2" "$1" glretrace -s - gears.trace >"$2.pnm"
}
# Once more when the first attempt fails: under load Xvfb now and then
# refuses a connection to the display it has just announced (seen as
# glretrace's "unable to open display"), as run_piglit.py also allows for.
replay "$build_dir/mesa-glx" mesa || replay "$build_dir/mesa-glx" mesa
replay "$build_dir" fixedgl || replay "$build_dir" fixedgl
"$ppm_diff" --expect-equal --label glxgears-retrace-snapshot fixedgl.pnm mesa.pnm
"$ppm_diff" --expect-equal --label glxgears-retrace-presented fixedgl.presented mesa.presented
