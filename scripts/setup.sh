#!/usr/bin/env bash
# Installs the Debian 12 packages texgen needs, only those missing. Idempotent; quick when
# everything is there. Run as root (or with sudo available).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libopenimageio-dev openimageio-tools libopenmesh-dev libglm-dev libembree-dev
  libtbb-dev libeigen3-dev libcli11-dev nlohmann-json3-dev libtinygltf-dev libhwy-dev
  libgtest-dev libgmock-dev libbenchmark-dev libnoise-dev
  parallel  # tests/cli: the scale-out job files run by GNU parallel (docs/scale-out.md)
  zlib1g-dev libisal-dev  # texture set files: CRC/Adler and slow deflate levels; fast levels
  povray  # `bench render` and `bench set` time it as a peer
  clang-14 libclang-rt-14-dev  # the `fuzz` preset: clang 14 and its libFuzzer + sanitizer runtimes
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# --- Step: the Khronos glTF-Validator (npm) that tests/surfaces/gltf_validator_test.cpp runs.
# Installs node/npm if missing, then the pinned package from its lockfile; skipped when
# node_modules already matches package-lock.json.
validator_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/tests/tools/gltf-validator"
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  echo "texgen setup: installing nodejs npm" >&2
  node_sudo=()
  if [ "$(id -u)" -ne 0 ]; then node_sudo=(sudo); fi
  "${node_sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${node_sudo[@]}" apt-get install -y -qq --no-install-recommends \
    nodejs npm >/dev/null
fi
if [ ! -f "$validator_dir/node_modules/.package-lock.json" ] ||
   [ "$validator_dir/package-lock.json" -nt "$validator_dir/node_modules/.package-lock.json" ]; then
  npm ci --prefix "$validator_dir" --silent --no-audit --no-fund >/dev/null
fi
# --- End of the glTF-Validator step.

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "texgen setup: installing ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
  "${missing[@]}" >/dev/null
