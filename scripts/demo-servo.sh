#!/usr/bin/env bash
# The visual servo's demo: installs and builds (as demo.sh does), then walks the robot by its
# head camera to the marker of servo-marker-offset (4 m, 30 degrees to the left, turned 45),
# writing out/servo-marker-offset/: the run's video (the 3-D view with the marker), what the
# robot's camera saw (the detection and the goal's error drawn on it), servo.csv and the servo's
# figures (servo-error.png: the error with the sway cancelled and as a sway-blind servo would take
# it; servo-topview.png: the path, the landings, the marker and the goal).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build
session=${1:-servo-marker-offset}
out=out/$session
./build/app/walksim run "assets/sessions/$session.yaml" --out "$out" --quiet \
  --video "$out/$session.mp4" --camera-video "$out/$session-camera.mp4"
echo "demo-servo: $out/$session.mp4 and $out/$session-camera.mp4 written"
