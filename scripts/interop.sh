#!/usr/bin/env bash
# Does texgen's textured-mesh output open right in Blender? Builds texgen if needed, installs
# Debian's Blender (and the numpy its glTF importer needs) if missing, writes one textured
# mesh in every export format (OBJ + MTL in the default blender flavour, glTF, PLY), imports
# each into headless Blender and checks the result against texgen's files: vertex, face and uv
# counts, the basecolor image on the Principled BSDF's Base Color, the normal image through a
# Normal Map node into Normal (OBJ with both of Blender's OBJ importers), the PLY's vertex
# colours; and, as a negative control, that `--mtl spec` is the miswiring this guards against.
# Prints one "interop: FORMAT: PASS|FAIL ..." line per case; exits non-zero on any failure.
# Not part of the unit tests (it needs Blender and a minute).
# Usage: scripts/interop.sh [MESH | builtin]   (default: ../shared/data/meshes/spot.obj if
# present, else `builtin`: texgen's built-in torus); output in build/interop/.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"

"$root/scripts/build.sh" release texgen >/dev/null
texgen="$root/build/release/tools/texgen"

missing=()
for p in blender python3-numpy; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "interop: installing ${missing[*]}" >&2
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y "${missing[@]}" >/dev/null
fi

mesh=()  # empty: the built-in torus
shared_mesh="$root/../shared/data/meshes/spot.obj"
if [ $# -gt 0 ] && [ "$1" != builtin ]; then
  mesh=("$(realpath "$1")")
elif [ $# -eq 0 ] && [ -f "$shared_mesh" ]; then
  mesh=("$(realpath "$shared_mesh")")
fi
if [ ${#mesh[@]} -gt 0 ]; then
  stem="$(basename "${mesh[0]%.*}")"
  echo "interop: mesh ${mesh[0]}"
else
  stem=torus
  echo "interop: mesh texgen's built-in torus"
fi

out="$root/build/interop"
rm -rf "$out"
cases=()
write() {  # FOLDER FORMAT [OPTION...]: the textured mesh in out/FOLDER
  local folder="$1" format="$2"
  shift 2
  "$texgen" -q mesh "${mesh[@]+"${mesh[@]}"}" --texture solid:marble --size 256 \
    --format "$format" "$@" -o "$out/$folder"
}
write obj obj
write obj-spec obj --mtl spec
write gltf gltf
write ply ply
cases+=("obj=obj:$out/obj/$stem.obj")
cases+=("obj (legacy importer)=obj-legacy:$out/obj/$stem.obj")
cases+=("gltf=gltf:$out/gltf/$stem.gltf")
cases+=("ply=ply:$out/ply/$stem.ply")
cases+=("obj --mtl spec (negative control)=obj:$out/obj-spec/$stem.obj:miswired")

log="$out/blender.log"
status=0
blender -b --factory-startup --python-exit-code 2 --python "$root/scripts/interop_blender.py" \
  -- "${cases[@]}" >"$log" 2>&1 || status=$?
grep '^interop: ' "$log" || true
verdicts="$(grep -c '^interop: .*: \(PASS\|FAIL\) ' "$log" || true)"
if [ "$status" -ne 0 ] || [ "$verdicts" -ne ${#cases[@]} ]; then
  echo "interop: FAIL (blender exited $status; log: $log)"
  exit 1
fi
echo "interop: all formats PASS (log: $log)"
