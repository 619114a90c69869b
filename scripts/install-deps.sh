#!/usr/bin/env bash
# Installs walksim's build and test dependencies from Debian 12's archive.
# Idempotent: when every package is already present it does nothing. Extra package names
# given as arguments are installed too (scripts/fuzz.sh asks for clang this way). Then the
# browser console's test driver, npm's puppeteer-core, into tests/serve/node_modules (from
# tests/serve/package-lock.json; Debian's node and npm when no node is installed).
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libbullet-dev libbullet-extras-dev liburdfdom-dev liburdfdom-headers-dev libconsole-bridge-dev
  libopencv-dev libpng-dev ffmpeg libassimp-dev tmux xvfb x11-utils
  slurm-wlm munge
  libegl-dev libgl-dev libgles-dev libopengl-dev libglvnd-dev libegl-mesa0 libgl1-mesa-dri
  libboost-dev chromium python3-websockets
  "$@"
)
# a node that came from elsewhere (nodesource) brings its own npm: Debian's would conflict
command -v node > /dev/null || PACKAGES+=(nodejs npm)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
else
  echo "install-deps: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -y -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

serve_tests="$(cd "$(dirname "$0")/.." && pwd)/tests/serve"
if [ -f "$serve_tests/node_modules/puppeteer-core/package.json" ]; then
  echo "install-deps: puppeteer-core present"
else
  echo "install-deps: installing puppeteer-core into tests/serve/node_modules"
  (cd "$serve_tests" && npm ci --no-audit --no-fund --loglevel=error)
fi
