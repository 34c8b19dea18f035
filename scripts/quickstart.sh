#!/usr/bin/env bash
# One-command set-up for a fresh Debian 12 machine (run as root):
#   bash scripts/quickstart.sh demo   install what is missing, build, run cases/demo.info
#   bash scripts/quickstart.sh test   install what is missing, build, run the whole test suite
# Environment: BUILD_DIR (default build), JOBS (default nproc).
set -euo pipefail
cd "$(dirname "$0")/.."
mode="${1:-demo}"
build="${BUILD_DIR:-build}"
jobs="${JOBS:-$(nproc)}"
# ccache hits across clones in other folders (CI builds a fresh clone).
export CCACHE_BASEDIR="$PWD"

packages=(cmake ninja-build g++ ccache libeigen3-dev libboost-dev libboost-filesystem-dev
          libboost-program-options-dev libtbb-dev libfmt-dev libgtest-dev libgmock-dev
          libbenchmark-dev nlohmann-json3-dev python3 python3-matplotlib)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "== installing: ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "error: packages missing (${missing[*]}); run as root or install them first" >&2
    exit 2
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

echo "== configuring ($build)"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
echo "== building with $jobs jobs"
cmake --build "$build" -j "$jobs"

case "$mode" in
  demo)
    echo "== running cases/demo.info"
    "$build/bin/rotorflow" run cases/demo.info --out "$build/demo"
    echo "== plots of the demo (matplotlib): $build/demo/plots/"
    ;;
  test)
    echo "== running the test suite"
    ctest --test-dir "$build" -j "$jobs" --output-on-failure --timeout 1500
    ;;
  *)
    echo "usage: bash scripts/quickstart.sh demo|test" >&2
    exit 2
    ;;
esac
