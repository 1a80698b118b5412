#!/usr/bin/env bash
# semdp setup for a fresh Debian 12 machine: installs the Debian packages that are missing
# (apt-get, with sudo when not root), builds, then runs what you ask for.
#
#   ./setup.sh          set up and run the main job: the viewer when there is one and a display,
#                       else the headless recorder: one PointPush1 episode with every overlay and
#                       the debugger's panels, written to out/PointPush1.mp4
#   ./setup.sh test     set up and run every test: the CTest suite (unit, command-line,
#                       rendering and format tests), then the unit tests again under
#                       AddressSanitizer and UndefinedBehaviorSanitizer
#   ./setup.sh build    set up and build only
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(
  cmake g++ make pkg-config git clang-format
  libmujoco-dev libqhull-dev libeigen3-dev coinor-libipopt-dev
  libglfw3-dev libimgui-dev libosmesa6-dev libgl-dev libstb-dev
  libgtest-dev libopenblas-dev nlohmann-json3-dev
  pybind11-dev python3-dev python3-numpy python3-pytest
  ffmpeg xvfb xauth xdotool
)

install_packages() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "setup: installing ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() {  # build DIR [cmake args...]
  local dir=$1
  shift
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
  cmake --build "$dir" -j2
}

run_tests() {
  build build
  (cd build && ctest -j2 --output-on-failure)
  echo "setup: unit tests again under AddressSanitizer + UndefinedBehaviorSanitizer"
  build build-sanitize -DSEMDP_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
  ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 \
    ./build-sanitize/tests/semdp_tests --gtest_brief=1
}

main_job() {
  build build
  # The shipped PointPush1 agent trained on the faithful physics (assets/policies/README.md),
  # else scripted subgoals.
  local policy
  policy=$(ls assets/policies/PointPush1-semdp-*.bin 2>/dev/null | head -n 1)
  [ -n "$policy" ] || policy=scripted
  if [ -n "${DISPLAY:-}" ]; then
    echo "setup: opening the viewer (F1 lists the keys; left-drag on the floor sets the subgoal)"
    exec ./build/semdp view PointPush1 --seed 100 --policy "$policy"
  fi
  # No display: the headless equivalent.
  mkdir -p out
  ./build/semdp record PointPush1 --out out/PointPush1.mp4 --episodes 1 --seed 100 --ui \
    --overlays all --size 1280x720 --policy "$policy"
  echo "setup: the video is out/PointPush1.mp4 (per-frame numbers in out/PointPush1.jsonl)"
}

install_packages
case "${1:-run}" in
  run) main_job ;;
  test) run_tests ;;
  build) build build ;;
  *) echo "usage: ./setup.sh [run|test|build]" >&2; exit 2 ;;
esac
