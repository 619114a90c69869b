#!/usr/bin/env bash
# Regenerates docs/gallery/: each figure of the paper beside ours, from the shipped sessions run
# with the humanoid walking in Bullet, and a still of the Fig. 3 video. Needs a build
# (./scripts/demo.sh or ./scripts/test.sh first).
set -euo pipefail
cd "$(dirname "$0")/.."
W=./build/app/walksim
OUT=$(mktemp -d)
G=docs/gallery
mkdir -p "$G"
for s in paper-fig3 paper-fig4-slow paper-fig4-medium paper-fig4-fast paper-fig5-orientation \
         paper-fig6-turn-in-place paper-fig7-lateral; do
  extra=()
  [ "$s" = paper-fig3 ] && extra=(--snapshot 12 --snapshot 19.5)
  "$W" run "assets/sessions/$s.yaml" --quiet --out "$OUT/$s" "${extra[@]}" > /dev/null
done
cp "$OUT/paper-fig3/topview.png" "$G/fig3-topview.png"
cp "$OUT/paper-fig3/cop-in-sole.png" "$G/fig3-cop-in-sole.png"
cp "$OUT/paper-fig3/cop-measured.png" "$G/fig3-cop-measured.png"
cp "$OUT/paper-fig3/snapshot-12.png" "$G/fig3-video-12s.png"
cp "$OUT/paper-fig3/snapshot-19.5.png" "$G/fig3-video-19.5s.png"
for v in slow medium fast; do cp "$OUT/paper-fig4-$v/fig4-forward-speed.png" "$G/fig4-$v.png"; done
cp "$OUT/paper-fig5-orientation/orientation.png" "$G/fig5-orientation.png"
cp "$OUT/paper-fig6-turn-in-place/topview.png" "$G/fig6-topview.png"
cp "$OUT/paper-fig7-lateral/fig7-lateral-speed.png" "$G/fig7-lateral-speed.png"
rm -rf "$OUT"
echo "gallery: $(ls "$G" | wc -l) figures in $G"
