# Shared by scripts/demo and scripts/test: install what is missing, build.
# shellcheck shell=bash
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
JOBS=${JOBS:-$(nproc)}

# Debian packages the build, the tests and the reference need; clang and its
# runtimes (libFuzzer, its sanitizers) build the GL-call fuzzer.
PACKAGES=(cmake g++ make pkg-config libgtest-dev libgmock-dev libbenchmark-dev
          libglm-dev libopenimageio-dev libosmesa6 libosmesa6-dev
          clang libclang-rt-14-dev
          libx11-dev libxext-dev xvfb x11-utils mesa-utils apitrace freeglut3-dev imagemagick
          piglit python3)

ensure_packages() {
  local missing=()
  for p in "${PACKAGES[@]}" "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "==> installing: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# build DIR [cmake args...]
build() {
  local dir=$1
  shift
  cmake -S "$ROOT" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
  cmake --build "$dir" -j"$JOBS"
}

# build_target DIR TARGET [cmake args...]: configures DIR, builds only TARGET
# (the fuzzer and TSan builds need one executable, not the whole tree).
build_target() {
  local dir=$1 target=$2
  shift 2
  cmake -S "$ROOT" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
  cmake --build "$dir" -j"$JOBS" --target "$target"
}

# start_xvfb: when DISPLAY is unset, starts Xvfb on a display it picks itself
# (-displayfd, so parallel tests never race for one) and exports DISPLAY;
# stop_xvfb ends it. Callers put stop_xvfb in their EXIT trap.
XVFB_PID=""
start_xvfb() {
  [ -n "${DISPLAY:-}" ] && return 0
  local out
  out=$(mktemp)
  Xvfb -displayfd 1 -screen 0 1024x768x24 -nolisten tcp >"$out" 2>/dev/null &
  XVFB_PID=$!
  local _
  for _ in $(seq 200); do
    if [ -s "$out" ]; then
      export DISPLAY=":$(head -n1 "$out")"
      rm -f "$out"
      return 0
    fi
    kill -0 "$XVFB_PID" 2>/dev/null || break
    sleep 0.05
  done
  rm -f "$out"
  echo "Xvfb did not start" >&2
  return 1
}

stop_xvfb() {
  [ -n "$XVFB_PID" ] && kill "$XVFB_PID" 2>/dev/null && wait "$XVFB_PID" 2>/dev/null
  XVFB_PID=""
  return 0
}
