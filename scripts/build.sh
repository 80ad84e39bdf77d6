#!/usr/bin/env bash
# Configures and builds a preset (default: release) after installing what is missing.
# Usage: scripts/build.sh [PRESET [TARGET...]]; no target builds everything (tests included).
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
shift || true
targets=()
for target in "$@"; do targets+=(--target "$target"); done
scripts/setup.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)" "${targets[@]+"${targets[@]}"}"
