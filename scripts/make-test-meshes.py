#!/usr/bin/env python3
"""Writes the project's own collision meshes and the mesh robot (standard library only).

  scenarios/robots/pabt_mesh_arm/meshes/unit_box.stl       a 1 m cube, centred (ASCII STL)
  scenarios/robots/pabt_mesh_arm/meshes/unit_cylinder.dae  radius 1 m, length 1 m along z, centred
  scenarios/robots/mesh_arm.urdf   single_arm.urdf with every collision box and cylinder
                                   replaced by those meshes, sized with <mesh scale>, named
                                   package://pabt_mesh_arm/meshes/...
  tests/world/data/meshes/         the same shapes as STL, OBJ and DAE, and bad files

Run from the repository root: python3 scripts/make-test-meshes.py
"""
import math
import os
import re

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SEGMENTS = 24


def cube():
    v = [(x, y, z) for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)]
    idx = {p: i for i, p in enumerate(v)}
    faces = []
    for axis in range(3):
        for sign in (-0.5, 0.5):
            corners = [p for p in v if p[axis] == sign]
            # Order the four corners counter-clockwise seen from outside.
            u, w = [a for a in range(3) if a != axis]
            ring = sorted(corners, key=lambda p: math.atan2(p[w], p[u]))
            if (sign > 0) != ((u, w) in ((0, 1), (1, 2), (2, 0))):
                ring.reverse()
            a, b, c, d = (idx[p] for p in ring)
            faces += [(a, b, c), (a, c, d)]
    return v, faces


def cylinder():
    v = []
    for z in (-0.5, 0.5):
        for k in range(SEGMENTS):
            t = 2 * math.pi * k / SEGMENTS
            v.append((math.cos(t), math.sin(t), z))
    v += [(0.0, 0.0, -0.5), (0.0, 0.0, 0.5)]
    bottom_c, top_c = 2 * SEGMENTS, 2 * SEGMENTS + 1
    faces = []
    for k in range(SEGMENTS):
        n = (k + 1) % SEGMENTS
        faces += [(k, n, SEGMENTS + n), (k, SEGMENTS + n, SEGMENTS + k)]
        faces += [(bottom_c, n, k), (top_c, SEGMENTS + k, SEGMENTS + n)]
    return v, faces


def fmt(x):
    return ("%.6f" % x).rstrip("0").rstrip(".") if x != 0 else "0"


def stl(vertices, faces, name):
    out = ["solid " + name]
    for f in faces:
        out.append("  facet normal 0 0 0\n    outer loop")
        out += ["      vertex %s %s %s" % tuple(fmt(c) for c in vertices[i]) for i in f]
        out.append("    endloop\n  endfacet")
    out.append("endsolid " + name)
    return "\n".join(out) + "\n"


def obj(vertices, faces):
    out = ["v %s %s %s" % tuple(fmt(c) for c in p) for p in vertices]
    out += ["f %d %d %d" % tuple(i + 1 for i in f) for f in faces]
    return "\n".join(out) + "\n"


def dae(vertices, faces, name):
    positions = " ".join(fmt(c) for p in vertices for c in p)
    indices = " ".join(str(i) for f in faces for i in f)
    return f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="{name}-mesh" name="{name}">
      <mesh>
        <source id="{name}-positions">
          <float_array id="{name}-positions-array" count="{3 * len(vertices)}">{positions}</float_array>
          <technique_common>
            <accessor source="#{name}-positions-array" count="{len(vertices)}" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="{name}-vertices"><input semantic="POSITION" source="#{name}-positions"/></vertices>
        <triangles count="{len(faces)}">
          <input semantic="VERTEX" source="#{name}-vertices" offset="0"/>
          <p>{indices}</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="Scene" name="Scene">
      <node id="{name}" name="{name}"><instance_geometry url="#{name}-mesh"/></node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#Scene"/></scene>
</COLLADA>
"""


def write(rel, text):
    path = os.path.join(ROOT, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def mesh_urdf():
    """single_arm.urdf, its collision boxes and cylinders as scaled meshes."""
    with open(os.path.join(ROOT, "scenarios/robots/single_arm.urdf")) as f:
        text = f.read()
    pkg = "package://pabt_mesh_arm/meshes/"

    def collision(m):
        body = m.group(0)
        body = re.sub(r'<box size="([^"]+)"/>',
                      lambda b: f'<mesh filename="{pkg}unit_box.stl" scale="{b.group(1)}"/>', body)
        body = re.sub(r'<cylinder radius="([^"]+)" length="([^"]+)"/>',
                      lambda c: f'<mesh filename="{pkg}unit_cylinder.dae" '
                                f'scale="{c.group(1)} {c.group(1)} {c.group(2)}"/>', body)
        return body

    text = re.sub(r"<collision>.*?</collision>", collision, text, flags=re.S)
    text = text.replace('<robot name="single_arm">', '<robot name="mesh_arm">')
    header = ("<!-- Generated by scripts/make-test-meshes.py from single_arm.urdf: the same robot,"
              " its collision\n     geometry as STL and COLLADA meshes in package pabt_mesh_arm."
              " Do not edit. -->\n")
    return text.replace("<robot ", header + "<robot ", 1)


def main():
    box, cyl = cube(), cylinder()
    write("scenarios/robots/pabt_mesh_arm/meshes/unit_box.stl", stl(*box, "unit_box"))
    write("scenarios/robots/pabt_mesh_arm/meshes/unit_cylinder.dae", dae(*cyl, "unit_cylinder"))
    write("scenarios/robots/mesh_arm.urdf", mesh_urdf())
    data = "tests/world/data/meshes/"
    write(data + "cube.stl", stl(*box, "cube"))
    write(data + "cube.obj", obj(*box))
    write(data + "cylinder.dae", dae(*cyl, "cylinder"))
    write(data + "empty.stl", "")
    write(data + "lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n")
    write(data + "flat.stl", stl([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 2)], "flat"))
    write(data + "garbage.dae", "this is not COLLADA\n")


if __name__ == "__main__":
    main()
