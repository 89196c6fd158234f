#!/bin/bash
# Build hfpd, its unit tests and the small scenes with AddressSanitizer and
# UndefinedBehaviorSanitizer and run the fast tests (doc/testing.md says
# which and what they found).
#
#   bash scripts/sanitize.sh [BUILD_DIR] [CTEST_REGEX]
#
# BUILD_DIR defaults to build-sanitize (a separate tree: the flags differ
# from the normal build's); CTEST_REGEX to the unit tests, the parameter
# and override tests and the small scenes of the extremes matrix. A first
# build takes about 25 minutes on 2 cores. Any sanitizer report fails the
# test that caused it (halt_on_error, and UBSan's checks do not recover).
# Leak checking is off: Open MPI and Trilinos keep allocations to the end
# of the process by design, which LeakSanitizer would report every time.
set -euo pipefail
source_dir=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$source_dir/build-sanitize}
tests=${2:-'^(pd|flow|coupling|coupled|parameters|overrides|extremes)/'}
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"

cmake -S "$source_dir" -B "$build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" > /dev/null
cmake --build "$build" -j"$(nproc)" --target hfpd

export ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd "$build"
ctest -j"$(nproc)" -R "$tests" --timeout 1800 --output-on-failure
