#!/usr/bin/env bash
# The push-survival map of the README: runs assets/sweeps/push-map.yaml into OUT (default
# out/push-map; resumed when OUT holds part of it), draws the maps (all phases, and each phase)
# and prints the table of the largest impulse survived in each direction and phase.
#   ./scripts/push-map.sh [OUT] [walksim sweep options, e.g. --jobs 8 or --slurm]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/push-map}
shift || true
[ -x build/app/walksim ] || { ./scripts/install-deps.sh; cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release; cmake --build build; }
walksim=./build/app/walksim
resume=()
[ -f "$out/sweep.json" ] && resume=(--resume)
"$walksim" sweep assets/sweeps/push-map.yaml --out "$out" "${resume[@]}" "$@"
[ -f "$out/results.csv" ] && [ "$(wc -l < "$out/results.csv")" -gt 1 ] || exit 0  # submitted to Slurm: not done yet

"$walksim" plot-sweep "$out" --x push.direction --y push.impulse --value fallen --reduce mean --out "$out/push-map.png"
for phase in 0 0.5 1; do
  "$walksim" plot-sweep "$out" --x push.direction --y push.impulse --value fallen --where "push.phase=$phase" \
    --out "$out/push-map-phase-$phase.png"
done

# the largest impulse survived, every smaller one survived too, by direction and phase
survived() {
  awk -F, -v d="$1" -v p="$2" '
    NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    $c["push.direction"] + 0 == d && $c["push.phase"] + 0 == p {
      imp = $c["push.impulse"] + 0
      if ($c["fallen"] == 1) { if (!fell || imp < first) first = imp; fell = 1 }
      else ok[imp] = 1
      if (imp > top) top = imp
    }
    END {
      best = -1
      for (i in ok) if ((!fell || i + 0 < first) && i + 0 > best) best = i + 0
      if (!fell) printf(">= %g", top); else if (best < 0) printf("none"); else printf("%g", best)
    }' "$out/results.csv"
}
directions="0 45 90 135 180 225 270 315"
echo
echo "Largest impulse survived [N s] (0 = a forward push, 90 = to the left), a 0.1 s push on the trunk:"
echo
printf '| single support |'; for d in $directions; do printf ' %s° |' "$d"; done; echo
printf '|---|'; for d in $directions; do printf -- '---|'; done; echo
for phase in 0 0.5 1; do
  case $phase in 0) name=start ;; 0.5) name=middle ;; 1) name=end ;; esac
  printf '| %s |' "$name"
  for d in $directions; do printf ' %s |' "$(survived "$d" "$phase")"; done
  echo
done
echo
echo "maps: $out/push-map.png, $out/push-map-phase-{0,0.5,1}.png"
