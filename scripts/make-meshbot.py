#!/usr/bin/env python3
"""Writes assets/robots/walksim_meshbot/, a robot as a user would bring one: a ROS-style package
(package.xml) whose URDF names its meshes by package:// URIs -- COLLADA (.dae) visuals, STL
collision meshes and no collision primitive at all -- with light hands whose fingers are
<mimic> joints, soles of 0.20 x 0.08 m, and the hip yaw joint after the hip pitch. Its body is walksim_humanoid.urdf's, every box
turned into a mesh file; the robot description beside it says only which links are the feet
and the trunk and its half-sitting posture (no servo: section).

Run from the source tree: python3 scripts/make-meshbot.py"""
import os
import re
import struct

SRC = "assets/robots/walksim_humanoid.urdf"
PKG = "walksim_meshbot"
OUT = os.path.join("assets/robots", PKG)


def box_triangles(sx, sy, sz):
    """The 12 triangles of a box centred on the origin, counter-clockwise seen from outside."""
    half = (sx / 2, sy / 2, sz / 2)
    faces = []
    for axis in range(3):
        u, v = (axis + 1) % 3, (axis + 2) % 3
        for sign in (-1, 1):
            corners = []
            for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):  # around the face
                p = [0.0, 0.0, 0.0]
                p[axis], p[u], p[v] = sign * half[axis], a * half[u], b * half[v]
                corners.append(tuple(p))
            if sign < 0:
                corners.reverse()  # (u, v, axis) is right-handed: reversed, the normal is -axis
            n = [0.0, 0.0, 0.0]
            n[axis] = float(sign)
            faces.append((n, [corners[0], corners[1], corners[2]]))
            faces.append((n, [corners[0], corners[2], corners[3]]))
    return faces


def write_stl(path, size):
    faces = box_triangles(*size)
    with open(path, "wb") as f:
        f.write(b"walksim_meshbot box".ljust(80, b" "))
        f.write(struct.pack("<I", len(faces)))
        for n, tri in faces:
            f.write(struct.pack("<3f", *n))
            for v in tri:
                f.write(struct.pack("<3f", *v))
            f.write(b"\0\0")


def write_dae(path, size):
    faces = box_triangles(*size)
    pos = " ".join("%.6g %.6g %.6g" % v for _, tri in faces for v in tri)
    nor = " ".join("%.6g %.6g %.6g" % tuple(n) for n, tri in faces for _ in tri)
    nv = 3 * len(faces)
    p = " ".join("%d %d" % (i, i) for i in range(nv))
    with open(path, "w") as f:
        f.write(f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="box" name="box"><mesh>
      <source id="box-pos"><float_array id="box-pos-a" count="{3 * nv}">{pos}</float_array>
        <technique_common><accessor source="#box-pos-a" count="{nv}" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
      <source id="box-nor"><float_array id="box-nor-a" count="{3 * nv}">{nor}</float_array>
        <technique_common><accessor source="#box-nor-a" count="{nv}" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
      <vertices id="box-v"><input semantic="POSITION" source="#box-pos"/></vertices>
      <triangles count="{len(faces)}"><input semantic="VERTEX" source="#box-v" offset="0"/>
        <input semantic="NORMAL" source="#box-nor" offset="1"/><p>{p}</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="scene"><node id="box-node">
    <instance_geometry url="#box"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
""")


def mesh_name(size):
    return "box_" + "x".join(("%g" % s).replace(".", "p") for s in size)


def yaw_after_pitch(urdf):
    """The hip yaw after the hip pitch, as on many published humanoids: the first hip joint (on
    the pelvis) becomes the pitch and the third (above the thigh) the yaw, names, axes and limits
    swapped, so that in half-sitting the yaw axis tilts with the pitch."""
    for side in ("l", "r"):
        blocks = {}
        for j in ("yaw", "pitch"):
            m = re.search(rf'<joint name="{side}_hip_{j}" type="revolute">.*?</joint>', urdf, flags=re.S)
            blocks[j] = m.group(0)
        swapped = {}
        for a, b in (("yaw", "pitch"), ("pitch", "yaw")):
            text = blocks[a].replace(f'name="{side}_hip_{a}"', f'name="{side}_hip_{b}"')
            for tag in ("axis", "limit"):
                mine = re.search(rf"<{tag} [^>]*/>", blocks[a]).group(0)
                theirs = re.search(rf"<{tag} [^>]*/>", blocks[b]).group(0)
                text = text.replace(mine, theirs)
            swapped[a] = text
        for j in ("yaw", "pitch"):
            urdf = urdf.replace(blocks[j], swapped[j])
        urdf = urdf.replace(f"{side}_hip_yaw_link", f"{side}_hip_pitch_link")
    return urdf


def main():
    urdf = open(SRC).read()
    os.makedirs(os.path.join(OUT, "meshes"), exist_ok=True)
    os.makedirs(os.path.join(OUT, "urdf"), exist_ok=True)
    sizes = set()

    def to_mesh(m, ext):
        size = tuple(float(v) for v in m.group(1).split())
        sizes.add(size)
        return f'<mesh filename="package://{PKG}/meshes/{mesh_name(size)}.{ext}"/>'

    out = []
    for part in re.split(r"(<visual>.*?</visual>|<collision>.*?</collision>)", urdf, flags=re.S):
        if part.startswith("<visual>"):
            part = re.sub(r'<box size="([^"]+)"/>', lambda m: to_mesh(m, "dae"), part)
        elif part.startswith("<collision>"):
            part = re.sub(r'<box size="([^"]+)"/>', lambda m: to_mesh(m, "stl"), part)
        out.append(part)
    urdf = "".join(out).replace('name="walksim_humanoid"', f'name="{PKG}"')
    urdf = yaw_after_pitch(urdf)
    # narrower feet: 0.20 x 0.08 soles, the foot meshes to match
    urdf = urdf.replace("box_0p22x0p14x0p03", "box_0p2x0p08x0p03")
    sizes.discard((0.22, 0.14, 0.03))
    sizes.add((0.2, 0.08, 0.03))
    # light hands on the forearms, each with two fingers that mimic the first finger joint
    def mesh_link(name, mass, inertia, z, size):  # a box link drawn and colliding as its meshes
        sizes.add(size)
        origin = f'<origin xyz="0 0 {z}" rpy="0 0 0"/>'
        mesh = f"package://{PKG}/meshes/{mesh_name(size)}"
        ixx, iyy, izz = inertia
        return f"""  <link name="{name}">
    <inertial><origin xyz="0 0 {z}"/><mass value="{mass}"/><inertia ixx="{ixx}" ixy="0" ixz="0" iyy="{iyy}" iyz="0" izz="{izz}"/></inertial>
    <visual>{origin}<geometry><mesh filename="{mesh}.dae"/></geometry><material name="joint"><color rgba="0.25 0.25 0.3 1"/></material></visual>
    <collision>{origin}<geometry><mesh filename="{mesh}.stl"/></geometry></collision>
  </link>
"""

    hands = []
    for side in ("l", "r"):
        hands.append(mesh_link(f"{side}_hand", "0.3", ("3.2e-4", "2.2e-4", "2.2e-4"), "-0.04", (0.05, 0.08, 0.08)))
        hands.append(f"""  <joint name="{side}_wrist" type="revolute">
    <parent link="{side}_forearm"/><child link="{side}_hand"/><origin xyz="0 0 -0.24" rpy="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-1.5" upper="1.5" effort="10" velocity="3"/>
  </joint>
""")
        for k, y in enumerate((0.025, -0.025)):
            hands.append(mesh_link(f"{side}_finger{k + 1}", "0.05", ("1.1e-5", "1.2e-5", "2.6e-6"), "-0.025",
                                   (0.02, 0.015, 0.05)))
            hands.append(f"""  <joint name="{side}_finger{k + 1}_joint" type="revolute">
    <parent link="{side}_hand"/><child link="{side}_finger{k + 1}"/><origin xyz="0 {y} -0.08" rpy="0 0 0"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="1.2" effort="2" velocity="3"/>""" +
                         (f"""
    <mimic joint="{side}_finger1_joint" multiplier="1" offset="0.1"/>""" if k == 1 else "") + """
  </joint>
""")
    urdf = urdf.replace("</robot>", "".join(hands) + "</robot>")
    with open(os.path.join(OUT, "urdf", PKG + ".urdf"), "w") as f:
        f.write("<?xml version=\"1.0\"?>\n<!-- written by scripts/make-meshbot.py from walksim_humanoid.urdf -->\n" +
                urdf.split("?>", 1)[1].lstrip() if urdf.startswith("<?xml") else urdf)
    for s in sorted(sizes):
        write_stl(os.path.join(OUT, "meshes", mesh_name(s) + ".stl"), s)
        write_dae(os.path.join(OUT, "meshes", mesh_name(s) + ".dae"), s)
    with open(os.path.join(OUT, "package.xml"), "w") as f:
        f.write(f"""<?xml version="1.0"?>
<package format="3">
  <name>{PKG}</name>
  <version>1.0.0</version>
  <description>A walksim test robot as published robots come: package:// meshes (DAE visuals, STL
    collision), mimic finger joints, light hands, narrow soles, the hip yaw after the hip pitch.</description>
  <maintainer email="walksim@example.org">walksim</maintainer>
  <license>MIT</license>
</package>
""")
    with open(os.path.join(OUT, PKG + ".yaml"), "w") as f:
        f.write(f"""# {PKG}: which links play which part, and its half-sitting posture -- nothing else (the
# servo and contact are the defaults for its mass; the meshes are found through package.xml).
urdf: urdf/{PKG}.urdf
trunk: torso
camera: camera
feet:
  left:  {{link: l_foot, sole_length: 0.20, sole_width: 0.08, sole_center: [0, 0, -0.105]}}
  right: {{link: r_foot, sole_length: 0.20, sole_width: 0.08, sole_center: [0, 0, -0.105]}}
postures:
  half_sitting:
    l_hip_pitch: -0.4991
    l_knee: 0.9038
    l_ankle_pitch: -0.4047
    r_hip_pitch: -0.4991
    r_knee: 0.9038
    r_ankle_pitch: -0.4047
    l_shoulder_roll: 0.1
    r_shoulder_roll: -0.1
    l_elbow: -0.3
    r_elbow: -0.3
""")


if __name__ == "__main__":
    main()
