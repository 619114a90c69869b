#!/usr/bin/env bash
# Regenerates the golden traces of every shipped session (tests/golden/sessions/NAME-MODE/:
# a compact set of trace columns at 10 Hz and the footsteps, in physics and open loop), and
# prints what changed against the ones it replaces. Run it on purpose, after a deliberate change
# of behaviour, and say why in the commit. Needs a build.
set -euo pipefail
cd "$(dirname "$0")/.."
W=./build/app/walksim
G=tests/golden/sessions
TMP=$(mktemp -d)
WALKER=t,phase,ref_vx,ref_vy,ref_wz,com_x,com_y,com_vx,com_vy,trunk_yaw,cop_x,cop_y,lfoot_x,lfoot_y,lfoot_yaw,rfoot_x,rfoot_y,rfoot_yaw,lcontact,rcontact,qp_status
MEASURED=meas_com_x,meas_com_y,meas_cop_x,meas_cop_y,meas_trunk_yaw,fallen
SERVO=servo_visible,servo_reached,servo_err_x,servo_err_y,servo_err_yaw,servo_vx,servo_vy,servo_wz  # a servo's run
# the named columns of a CSV, in that order
cut_columns() {
  awk -F, -v want="$1" 'NR == 1 { n = split(want, w, ","); for (i = 1; i <= NF; i++) idx[$i] = i;
                                  for (k = 1; k <= n; k++) if (!(w[k] in idx)) { print "no column " w[k] > "/dev/stderr"; exit 1 } }
                        { line = ""; for (k = 1; k <= n; k++) line = line (k > 1 ? "," : "") $(idx[w[k]]); print line }' "$2"
}
changed=0
for s in assets/sessions/*.yaml; do
  name=$(basename "$s" .yaml)
  for mode in physics open-loop; do
    flags=(--trace-rate 10 --no-plots --quiet)
    cols=$WALKER,$MEASURED
    if [ "$mode" = open-loop ]; then flags+=(--no-physics); cols=$WALKER; fi
    out="$TMP/$name-$mode"
    "$W" run "$s" "${flags[@]}" --out "$out/run" > /dev/null || true  # a fall (exit 3) is recorded as it is
    if head -1 "$out/run/trace.csv" | grep -q servo_visible; then cols=$cols,$SERVO; fi
    mkdir -p "$out/golden"
    cut_columns "$cols" "$out/run/trace.csv" > "$out/golden/trace.csv"
    cp "$out/run/footsteps.csv" "$out/golden/footsteps.csv"
    dst="$G/$name-$mode"
    if [ -d "$dst" ] && ! "$W" diff "$dst" "$out/golden" > "$TMP/diff.txt"; then
      echo "== $name ($mode) changed:"; cat "$TMP/diff.txt"; changed=$((changed + 1))
    elif [ ! -d "$dst" ]; then
      echo "== $name ($mode): new"
    fi
    mkdir -p "$dst"
    cp "$out/golden/trace.csv" "$out/golden/footsteps.csv" "$dst/"
  done
done
rm -rf "$TMP"
echo "golden: $(ls "$G" | wc -l) sessions in $G, $changed changed"
