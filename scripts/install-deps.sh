#!/usr/bin/env bash
# Installs walksim's build and test dependencies from Debian 12's archive.
# Idempotent: when every package is already present it does nothing. Extra package names
# given as arguments are installed too (scripts/fuzz.sh asks for clang this way).
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libbullet-dev libbullet-extras-dev liburdfdom-dev liburdfdom-headers-dev libconsole-bridge-dev
  libopencv-dev libpng-dev ffmpeg libassimp-dev tmux xvfb x11-utils
  slurm-wlm munge
  libegl-dev libgl-dev libgles-dev libopengl-dev libglvnd-dev libegl-mesa0 libgl1-mesa-dri
  "$@"
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -y -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
