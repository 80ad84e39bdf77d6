#!/usr/bin/env bash
# Installs what is missing, builds, runs the whole test suite, then a short fuzzing pass of
# every reader of outside data (scripts/fuzz.sh: a few seconds per harness).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh release
ctest --preset release -j "$(nproc)"
scripts/fuzz.sh 5
