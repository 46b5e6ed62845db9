#!/usr/bin/env bash
# Installs the Debian packages aobest needs that are not installed yet, with
# apt-get (as root, or through sudo). Does nothing when all are there.
set -euo pipefail

packages=(cmake g++ make pkg-config libeigen3-dev doctest-dev libbullet-dev libassimp-dev libsimbody-dev
          libboost-dev libcli11-dev nlohmann-json3-dev libopenmpi-dev openmpi-bin zlib1g-dev python3-matplotlib
          libjs-three chromium)

missing=()
for package in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$package")
    fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

as_root=()
if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
    as_root=(sudo)
fi
echo "install-deps: installing ${missing[*]}"
"${as_root[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
