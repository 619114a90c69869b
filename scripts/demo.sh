#!/usr/bin/env bash
# Installs what is missing, builds (Release) and runs the paper's Fig. 3 session with the
# humanoid walking in Bullet, writing trace, footsteps, run.json, plots and the video
# out/paper-fig3/paper-fig3.mp4 (with a still at 12 s) into out/paper-fig3/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build
mkdir -p out/paper-fig3
./build/app/walksim run assets/sessions/paper-fig3.yaml --video out/paper-fig3/paper-fig3.mp4 --snapshot 12 "$@"
