#!/usr/bin/env bash
# hfpd set-up and entry point for a fresh Debian 12 machine (run as root, or
# with the packages already installed):
#   bash scripts/hfpd.sh run [SCENE.prm]   install, build (Release), run a scene
#   bash scripts/hfpd.sh test              install, build, run the test suite
set -euo pipefail
cd "$(dirname "$0")/.."

# python3 and procps (pgrep): the tests of tests/extremes and tests/scripts.
packages="libdeal.ii-dev libmumps-dev libopenblas0-serial numdiff cmake make g++ openmpi-bin clang-format git python3 procps"
missing=""
for p in $packages; do
  dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "hfpd: installing Debian packages:$missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends $missing
fi

# OpenMPI refuses to run as root without these (CI runs as root).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"

case "${1:-run}" in
  run)
    scene="${2:-prm/single_crack_diffusion_coarse.prm}"
    ./build/hfpd "$scene"
    ;;
  test)
    # deal.II's test targets are built when they run; -j2 fits this machine.
    ctest --test-dir build -j"$(nproc)" --output-on-failure
    ;;
  *)
    echo "usage: bash scripts/hfpd.sh run [SCENE.prm] | test" >&2
    exit 1
    ;;
esac
