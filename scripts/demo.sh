#!/usr/bin/env bash
# The main job on its built-in defaults, into ./out: a marble texture set and its preview on
# a sphere, then the built-in torus textured with marble (UV atlas, baked maps, OBJ + MTL)
# and its preview, then Turk's reaction-diffusion spots (a tileable set) and their preview,
# then a texture synthesised from a sample image (a tileable set with its quality report) and
# the same sample grown over the torus' surface (a textured mesh) with their previews.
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
sample="$root/../shared/data/exemplars/pebbles.png"
if [[ ! -f "$sample" ]]; then  # no shared data: a sample cut from the marble written above
  sample=out/sample.png
  oiiotool out/marble_basecolor.png --cut 96x96+300+300 -o "$sample"
fi
name="$(basename "${sample%.*}")"
"$texgen" synth "$sample" -o out
"$texgen" preview out --name "$name" --mesh sphere -o "out/${name}_preview.png"
"$texgen" synth "$sample" --mesh out/torus.obj --name "${name}_torus" -o out
"$texgen" preview out --name "${name}_torus" --mesh "out/${name}_torus.obj" -o "out/${name}_torus_preview.png"
