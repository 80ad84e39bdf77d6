#!/usr/bin/env bash
# The main job on its built-in defaults, into ./out: a marble texture set and its preview on
# a sphere, then the built-in torus textured with marble (UV atlas, baked maps, OBJ + MTL)
# and its preview, then Turk's reaction-diffusion spots (a tileable set) and their preview.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/build.sh" release texgen  # only what the demo runs; scripts/test.sh builds the rest
texgen="$root/build/release/tools/texgen"
"$texgen" solid marble -o out
"$texgen" preview out --name marble --mesh sphere -o out/marble_preview.png
"$texgen" mesh --texture solid:marble -o out
"$texgen" preview out --name torus --mesh out/torus.obj -o out/torus_preview.png
"$texgen" rd spots -o out
"$texgen" preview out --name spots --mesh sphere -o out/spots_preview.png
