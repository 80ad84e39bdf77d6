#!/usr/bin/env bash
# Installs the Debian 12 packages texgen needs, only those missing. Idempotent; quick when
# everything is there. Run as root (or with sudo available).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libopenimageio-dev openimageio-tools libopenmesh-dev libglm-dev libembree-dev
  libtbb-dev libeigen3-dev libcli11-dev nlohmann-json3-dev libtinygltf-dev libhwy-dev
  libgtest-dev libgmock-dev libbenchmark-dev libnoise-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "texgen setup: installing ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
  "${missing[@]}" >/dev/null
