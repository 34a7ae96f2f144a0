#!/usr/bin/env bash
# IsometricMorph: the one entry point.
#   ./run.sh demo    install what is missing, build, morph the bundled horse poses into out/demo/
#   ./run.sh test    install what is missing, build, run every test (ctest under xvfb-run)
#   ./run.sh bench   install what is missing, build, benchmark on ../shared/data into out/bench/
#   ./run.sh baselines  regenerate the baseline images (look at each one before committing)
#   ./run.sh sanitize   the core's tests and fuzzer under AddressSanitizer and UndefinedBehaviorSanitizer
#   ./run.sh fuzz N [seed]  N random cases through the sanitized core and N through the VTK filter
#   ./run.sh build   install what is missing and build only
#   ./run.sh package install what is missing, build, and make the Debian package in build/package/
set -euo pipefail
cd "$(dirname "$0")"
ROOT=$PWD
BUILD=$ROOT/build
JOBS=$(nproc)

# Debian 12 packages: ParaView 5.11 and its development files, the dev
# packages its CMake configuration looks for (Qt5 and VTK's third-party
# libraries; each one was found missing by configuring against a bare
# paraview-dev), Eigen, the Boost Graph Library and CHOLMOD for the core, Xvfb for
# rendering without a display, mpiexec for the MPI tests, and expat's headers for
# the MPI tests' work-around of its reparse deferral (Testing/MPI/ExpatNoDeferral.c),
# dpkg-dev and file for the Debian package (cpack's dpkg-shlibdeps finds the
# package's library dependencies; file tells it which files are binaries),
# git, for the revision the build records (vtkIsometricMorphVersion), and
# OpenBLAS for CHOLMOD's factorisation: without it Debian falls back on the
# reference BLAS, which makes the set-up 1.7 times slower at 338k triangles.
PACKAGES=(
  cmake ninja-build g++ pkg-config
  paraview paraview-dev python3-paraview
  libeigen3-dev libboost-graph-dev libsuitesparse-dev
  qtbase5-dev qttools5-dev libqt5svg5-dev qtxmlpatterns5-dev-tools libqt5x11extras5-dev libqt5opengl5-dev
  libutfcpp-dev libhdf5-dev libogg-dev libtheora-dev libswscale-dev libavformat-dev libavcodec-dev
  libfreetype-dev libgl2ps-dev libnetcdf-dev
  libgdal-dev libopenmpi-dev openmpi-bin libglew-dev libdouble-conversion-dev
  xvfb xauth python3-matplotlib libexpat1-dev
  dpkg-dev file git libopenblas0-pthread
)

setup() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "== installing: ${missing[*]}"
    local sudo=""
    [ "$(id -u)" -ne 0 ] && sudo=sudo
    export DEBIAN_FRONTEND=noninteractive
    $sudo apt-get update -qq
    $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  fi
}

build() {
  setup
  if [ ! -f "$BUILD/build.ninja" ]; then
    echo "== configuring $BUILD"
    cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release >"$ROOT/.configure.log" 2>&1 ||
      { cat "$ROOT/.configure.log"; exit 1; }
  fi
  echo "== building"
  cmake --build "$BUILD" -j "$JOBS" >"$ROOT/.build.log" 2>&1 || { tail -50 "$ROOT/.build.log"; exit 1; }
}

# Xvfb resets itself whenever its last client disconnects, and a client that
# connects during the reset fails with "bad X server connection": between two
# ctest rendering tests that happened about once in three runs. -noreset keeps
# one server state for the whole command.
xvfb() { xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$@"; }

plugin() { echo "$BUILD/lib/paraview-5.11/plugins/IsometricMorph/IsometricMorph.so"; }

demo() {
  build
  local out=$ROOT/out/demo
  rm -rf "$out" && mkdir -p "$out"
  echo "== morph of the bundled horse poses (C++ pipeline): 21 frames"
  "$BUILD/bin/MorphPLY" Data/horse-gallop-0001.ply Data/horse-gallop-0020.ply "$out/horse" 21
  echo "== renderings, shape space beside the linear blend (pvpython and the plugin)"
  xvfb pvpython Examples/demo_render.py "$(plugin)" Data "$out"
  echo "== skeleton morph, walk frame 0 to 240 (pvpython and the plugin)"
  xvfb pvpython Examples/demo_skeleton.py "$(plugin)" Data "$out"
  echo "== keyframe series: the horse gallop keyframes played isometrically beside the linear blend (pvpython)"
  xvfb pvpython Examples/demo_sequence.py "$(plugin)" Data "$out"
  echo "== motion capture: walk.bvh read by the BVH reader, resampled 4x, bone lengths beside the linear blend's"
  xvfb pvpython Examples/demo_mocap.py "$(plugin)" "$BUILD/Data/walk.bvh" "$out"
  echo "== the same keyframes resampled 10x by the C++ example"
  "$BUILD/bin/MorphSequence" "$out/keyframes.pvd" "$out/sequence" 10
  echo "== metrics (Documentation/metrics.md), shape space vs linear blend (and the other methods, the default Refined last)"
  for method in Linear LeastSquares DeformationGradient Paper Refined; do
    "$BUILD/bin/MorphBenchmark" --mesh horse Data/horse-gallop-0001.ply Data/horse-gallop-0020.ply \
      --method "$method" --frames 20 --csv "$out/metrics.csv"
  done
  echo "== wrote $out"
  ls "$out" | sed -n '1,3p;$p'
}

# CTest lists skipped tests without their reasons; each one prints its reason.
skip_reasons() {
  awk '/^[0-9]+\/[0-9]+ Testing: /{name=$3} /^skipped: /{print "== " name " was skipped: " substr($0, 10)}' \
    "$1/Testing/Temporary/LastTest.log" 2>/dev/null || true
}

# ctest in build folder $1 (through the command in $2..., if any), then why
# any test was skipped; the exit code is ctest's.
run_ctest() {
  local dir=$1 rc=0
  shift
  (cd "$dir" && "$@" ctest --output-on-failure --no-tests=error -j 2) || rc=$?
  skip_reasons "$dir"
  return $rc
}

run_tests() {
  build
  run_ctest "$BUILD" xvfb
}

# Regenerate every baseline image from the current build. Only after looking
# at every changed image (git diff shows which): a baseline is what the tests
# hold the product to.
baselines() {
  build
  local dir=$ROOT/Testing/Baselines tmp=$BUILD/Testing/Temporary
  mkdir -p "$dir"
  rm -f "$dir"/*.png "$tmp"/*.png
  (cd "$BUILD" && xvfb ctest -L image -E mismatch >/dev/null 2>&1 || true)
  local n=0
  for f in "$tmp"/*.png; do
    case "$f" in *.diff.png | *.valid.png) continue ;; esac
    cp "$f" "$dir/" && n=$((n + 1))
  done
  echo "== wrote $n baselines into $dir; look at each before committing (git diff --stat $dir)"
}

# The VTK-free core, its tests and the seeded fuzzer built with
# AddressSanitizer and UndefinedBehaviorSanitizer (a separate build tree).
SANITIZE=$ROOT/build-sanitize
sanitize_build() {
  setup
  if [ ! -f "$SANITIZE/build.ninja" ]; then
    cmake -S "$ROOT/Testing/Fuzz" -B "$SANITIZE" -G Ninja >"$ROOT/.sanitize.log" 2>&1 ||
      { cat "$ROOT/.sanitize.log"; exit 1; }
  fi
  echo "== building the sanitizer build"
  cmake --build "$SANITIZE" -j "$JOBS" >"$ROOT/.sanitize.log" 2>&1 || { tail -50 "$ROOT/.sanitize.log"; exit 1; }
}

sanitize() {
  sanitize_build
  run_ctest "$SANITIZE"
}

# Long fuzzing runs: the seeded fuzzers with N cases each (all exit non-zero
# on any failure and print what failed, by hazard).
fuzz() {
  local cases=${1:?usage: ./run.sh fuzz N [seed]} seed=${2:-1}
  sanitize_build
  build
  echo "== $cases cases through the core, under the sanitizers"
  "$SANITIZE/FuzzCore" "$cases" "$seed"
  echo "== $cases cases through vtkIsometricMorph"
  "$BUILD/bin/FuzzFilter" "$cases" "$seed"
  echo "== $cases BVH clips through the parser, under the sanitizers"
  "$SANITIZE/FuzzBVH" "$cases" "$seed"
}

bench() {
  build
  # One process per mesh and method; the report and plots are regenerated in
  # Documentation/benchmark from the CSV the runs write.
  /usr/bin/python3 Benchmarks/benchmark.py --build "$BUILD" --shared "$ROOT/../shared/data" \
    --out "$ROOT/out/bench" --report "$ROOT/Documentation/benchmark"
}

package() {
  build
  (cd "$BUILD" && cpack -G DEB -B "$BUILD/package" >/dev/null)
  ls "$BUILD"/package/isometricmorph_*.deb
}

case "${1:-}" in
  demo) demo ;;
  test) run_tests ;;
  bench) bench ;;
  baselines) baselines ;;
  sanitize) sanitize ;;
  fuzz) shift; fuzz "$@" ;;
  build) build ;;
  package) package ;;
  *) sed -n '2,10p' "$0"; exit 2 ;;
esac
