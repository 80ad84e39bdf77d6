#!/usr/bin/env bash
# The main job on its built-in default: a marble texture set in ./out.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/build.sh" release
"$root/build/release/tools/texgen" solid marble -o out
