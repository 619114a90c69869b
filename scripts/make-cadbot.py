#!/usr/bin/env python3
"""Writes assets/robots/walksim_cadbot/, a humanoid as a CAD exporter writes one: about 1.3 m and
33 kg (walksim_humanoid.urdf's body made by scripts/make_robot.py at lengths x 0.85, masses x
0.56), six-joint legs with the hip pitch, roll and yaw in that order, every link's inertia with
products (each box's tensor turned by an rpy of its own and written in the link frame, as CAD
writes the inertia of parts that are not boxes aligned with their joints), binary STL meshes for
its visuals and collisions named by paths relative to the URDF, and no package.xml. Its robot
description is the starter `walksim robot-info` writes, unedited:

    python3 scripts/make-cadbot.py
    build/app/walksim robot-info assets/robots/walksim_cadbot/urdf/walksim_cadbot.urdf --describe \\
        > assets/robots/walksim_cadbot/urdf/walksim_cadbot.yaml
"""
import importlib.util
import math
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
NAME = "walksim_cadbot"
OUT = os.path.join("assets/robots", NAME)
spec = importlib.util.spec_from_file_location("meshbot", os.path.join(HERE, "make-meshbot.py"))
meshbot = importlib.util.module_from_spec(spec)
spec.loader.exec_module(meshbot)


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def rpy(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    rz = [[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]]
    ry = [[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]]
    rx = [[1, 0, 0], [0, cr, -sr], [0, sr, cr]]
    return matmul(rz, matmul(ry, rx))


def turned(k, attrs):
    """Link k's principal moments turned by an rpy of its own (up to 0.4 rad): R D R'. A cube's
    equal moments are made unequal first (by 10%: a part of a real robot is no cube), or no turn
    would give them products."""
    m = [float(attrs["ixx"]), float(attrs["iyy"]), float(attrs["izz"])]
    if max(m) < 1.05 * min(m):
        m = [m[0], 0.9 * m[1], 1.1 * m[2]]
    d = [[m[0], 0, 0], [0, m[1], 0], [0, 0, m[2]]]
    r = rpy(0.35 * math.sin(1.7 * k), 0.3 * math.cos(2.3 * k), 0.4 * math.sin(0.9 * k + 1))
    i = matmul(r, matmul(d, [list(c) for c in zip(*r)]))
    return (f'<inertia ixx="{i[0][0]:.6g}" ixy="{i[0][1]:.6g}" ixz="{i[0][2]:.6g}" '
            f'iyy="{i[1][1]:.6g}" iyz="{i[1][2]:.6g}" izz="{i[2][2]:.6g}"/>')


def main():
    urdf = subprocess.run([sys.executable, os.path.join(HERE, "make_robot.py"), "0.85", "0.56", NAME],
                          check=True, capture_output=True, text=True).stdout
    urdf = meshbot.yaw_after_pitch(urdf)
    count = [0]

    def inertia(m):
        count[0] += 1
        return m.group(1) + turned(count[0], dict(re.findall(r'(\w+)="([^"]+)"', m.group(2))))

    urdf = re.sub(r'(<mass value="[^"]+"/>)<inertia ([^/]+)/>', inertia, urdf)
    sizes = set()

    def to_mesh(m):
        size = tuple(float(v) for v in m.group(1).split())
        sizes.add(size)
        return f'<mesh filename="../meshes/{meshbot.mesh_name(size)}.stl"/>'

    urdf = re.sub(r'<box size="([^"]+)"/>', to_mesh, urdf)
    urdf = re.sub(r"<!--.*?-->", "<!-- written by scripts/make-cadbot.py -->", urdf, count=1)
    os.makedirs(os.path.join(OUT, "meshes"), exist_ok=True)
    os.makedirs(os.path.join(OUT, "urdf"), exist_ok=True)
    with open(os.path.join(OUT, "urdf", NAME + ".urdf"), "w") as f:
        f.write(urdf)
    for s in sorted(sizes):
        meshbot.write_stl(os.path.join(OUT, "meshes", meshbot.mesh_name(s) + ".stl"), s)


if __name__ == "__main__":
    main()
