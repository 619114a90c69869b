#!/usr/bin/env python3
"""The largest sideways push the stance sole alone can take, by the LIPM (the paper's eq. (7)-(8)):
from the CoM's position and velocity where the push begins (read from an unpushed run's trace), a
push of J N s over its duration, the CoP held on the sole's outer edge from the push's first
instant; the push is taken when the DCM (c + c'/omega) is still on the sole's side of that edge
when the push ends. A push towards the stance side cannot be caught by a step (the swing foot
lands on the other side of the stance foot, and a DCM beyond the stance sole runs away from any
CoP on it), so this is the ceiling of the push map's cell without angular momentum.

  scripts/push-bound.py TRACE.csv --stance-y Y --half-width W --times 4.4 4.7 5.0
    [--side -1] [--mass M] [--com-height H] [--duration 0.1]

Defaults: our humanoid (58.65 kg, 0.81 m, 0.07 m) pushed to its right (--side -1).
"""
import argparse
import csv
import math


def main():
    a = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    a.add_argument("trace")
    a.add_argument("--stance-y", type=float, required=True, help="the stance sole's centre, y [m]")
    a.add_argument("--half-width", type=float, default=0.07, help="half the sole's width [m]")
    a.add_argument("--side", type=int, default=-1, choices=[-1, 1], help="the push's direction along y")
    a.add_argument("--times", type=float, nargs="+", required=True, help="the push's start [s]")
    a.add_argument("--mass", type=float, default=58.65)
    a.add_argument("--com-height", type=float, default=0.81)
    a.add_argument("--duration", type=float, default=0.1)
    o = a.parse_args()
    rows = list(csv.DictReader(open(o.trace)))
    w = math.sqrt(9.81 / o.com_height)
    edge = o.stance_y + o.side * o.half_width

    # With the CoP p on the edge and the push's acceleration a over its duration T, the DCM moves
    # by xi' = omega (xi - p) + a / omega, so xi(T) - p = (xi0 - p) e^(omega T) + a (e^(omega T) - 1) / omega^2:
    # it ends on the edge for the impulse m a T below.
    grow = math.exp(w * o.duration)
    for t0 in o.times:
        r = min(rows, key=lambda x: abs(float(x["t"]) - t0))
        c, v = float(r["meas_com_y"]), float(r["meas_com_vy"])
        margin = -o.side * (c + v / w - edge)  # the DCM's distance inside the edge
        impulse = max(0.0, o.mass * w * w * o.duration * margin * grow / (grow - 1.0))
        print(f"t {t0:.3f} s: CoM y {c:+.4f} m, vy {v:+.4f} m/s, DCM {c + v / w:+.4f} m, edge {edge:+.4f} m: "
              f"the sole takes up to {impulse:.1f} N s")


if __name__ == "__main__":
    main()
