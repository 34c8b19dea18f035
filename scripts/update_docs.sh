#!/usr/bin/env bash
# Regenerates docs/parameters.md and the parameter tables of the plugin READMEs
# from the schemas (rotorflow describe --markdown); the test
# docs_parameters_up_to_date fails until this has been run after a schema change.
# Environment: BUILD_DIR (default build), holding a built rotorflow.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${BUILD_DIR:-build}"
cmake -DEXE="$build/bin/rotorflow" -DSOURCE="$PWD" -DUPDATE=ON -P tests/check_docs.cmake
