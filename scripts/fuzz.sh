#!/usr/bin/env bash
# libFuzzer runs of the case-file, PLOT3D and C81 readers (issue 18), ASan+UBSan,
# FUZZ_SECONDS each (default 20) from a corpus seeded with cases/, tests/bad_input/
# and ../shared/data. Not part of .ci/run (it needs clang and a build of its own):
#   bash scripts/fuzz.sh
# A finding leaves crash-*/timeout-*/oom-* in the build folder and fails ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${BUILD_DIR:-build-fuzz}"
export CCACHE_BASEDIR="$PWD"
CXX="${CXX:-clang++-14}" cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DROTORFLOW_FUZZ=ON -DROTORFLOW_BUILD_BENCH=OFF -Dfuzz_seconds="${FUZZ_SECONDS:-20}" \
  -DROTORFLOW_ONLY="core/grid;core/liftingline" >/dev/null
cmake --build "$build" -j "${JOBS:-$(nproc)}" --target fuzz_case_file fuzz_plot3d fuzz_c81
ctest --test-dir "$build" -L fuzz -j "${JOBS:-$(nproc)}" --output-on-failure
