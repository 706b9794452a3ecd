#!/usr/bin/env python3
"""Writes the meshes scenes/meshes.json uses: a (3, 2) torus knot as OBJ with
vertex normals, uvs and an MTL file, and a bumpy sphere as binary
little-endian PLY with normals; and the icosahedron the CS488 Lua tests read
(tests/io/lua/every_call.lua), an OBJ of positions and faces only.
Run from the repository root."""
import math
import struct


def knot_point(t, p=2, q=3):
    r = math.cos(q * t) + 2
    return (r * math.cos(p * t), -math.sin(q * t), r * math.sin(p * t))


def sub(a, b): return tuple(x - y for x, y in zip(a, b))
def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def norm(a):
    n = math.sqrt(sum(x * x for x in a))
    return tuple(x / n for x in a)


def torus_knot(segments=240, sides=16, radius=0.35):
    verts, normals, uvs, faces = [], [], [], []
    for i in range(segments):
        t = 2 * math.pi * i / segments
        c, n = knot_point(t), knot_point(t + 1e-3)
        tangent = norm(sub(n, c))
        side = norm(cross(tangent, (0, 1, 0)))
        up = cross(side, tangent)
        for j in range(sides):
            a = 2 * math.pi * j / sides
            d = tuple(math.cos(a) * s + math.sin(a) * u for s, u in zip(side, up))
            verts.append(tuple(ci + radius * di for ci, di in zip(c, d)))
            normals.append(d)
            uvs.append((i / segments, j / sides))
    for i in range(segments):
        for j in range(sides):
            a = i * sides + j
            b = ((i + 1) % segments) * sides + j
            c = ((i + 1) % segments) * sides + (j + 1) % sides
            d = i * sides + (j + 1) % sides
            faces.append((a, b, c, d))
    return verts, normals, uvs, faces


def write_knot():
    v, n, uv, f = torus_knot()
    with open("scenes/meshes/knot.mtl", "w") as m:
        m.write("# vkray: materials of knot.obj\n")
        m.write("newmtl copper\nKa 0.05 0.03 0.02\nKd 0.72 0.38 0.2\nKs 0.6 0.45 0.35\nNs 60\n\n")
        m.write("newmtl jade\nKa 0.01 0.04 0.03\nKd 0.2 0.6 0.4\nKs 0.3 0.3 0.3\nNs 24\n")
    with open("scenes/meshes/knot.obj", "w") as o:
        o.write("# vkray: a (3, 2) torus knot with normals and uvs, two material groups\n")
        o.write("mtllib knot.mtl\n")
        o.writelines(f"v {x:.5f} {y:.5f} {z:.5f}\n" for x, y, z in v)
        o.writelines(f"vn {x:.5f} {y:.5f} {z:.5f}\n" for x, y, z in n)
        o.writelines(f"vt {a:.5f} {b:.5f}\n" for a, b in uv)
        half = len(f) // 2
        for k, face in enumerate(f):
            if k == 0: o.write("usemtl copper\n")
            if k == half: o.write("usemtl jade\n")
            o.write("f " + " ".join(f"{i + 1}/{i + 1}/{i + 1}" for i in face) + "\n")


def write_blob(stacks=48, slices=96):
    verts, normals, faces = [], [], []
    def radius(theta, phi): return 1 + 0.12 * math.sin(5 * phi) * math.sin(4 * theta)
    def point(theta, phi):
        r = radius(theta, phi)
        return (r * math.sin(theta) * math.cos(phi), r * math.cos(theta), r * math.sin(theta) * math.sin(phi))
    for i in range(stacks + 1):
        theta = math.pi * i / stacks
        for j in range(slices):
            phi = 2 * math.pi * j / slices
            p = point(theta, phi)
            e = 1e-4
            du = sub(point(theta + e, phi), point(theta - e, phi))
            dv = sub(point(theta, phi + e), point(theta, phi - e))
            nrm = cross(dv, du) if 0 < i < stacks else (0, 1 if i == 0 else -1, 0)
            verts.append(p)
            normals.append(norm(nrm) if any(nrm) else (0, 1, 0))
    for i in range(stacks):
        for j in range(slices):
            a, b = i * slices + j, i * slices + (j + 1) % slices
            c, d = a + slices, b + slices
            faces.append((a, b, d, c))  # counter-clockwise seen from outside
    with open("scenes/meshes/blob.ply", "wb") as f:
        header = ("ply\nformat binary_little_endian 1.0\ncomment vkray: a bumpy sphere\n"
                  f"element vertex {len(verts)}\nproperty float x\nproperty float y\nproperty float z\n"
                  "property float nx\nproperty float ny\nproperty float nz\n"
                  f"element face {len(faces)}\nproperty list uchar int vertex_indices\nend_header\n")
        f.write(header.encode())
        for p, n in zip(verts, normals):
            f.write(struct.pack("<6f", *p, *n))
        for face in faces:
            f.write(struct.pack("<B4i", 4, *face))


def write_icosahedron():
    # the 12 vertices (0, +-1, +-g) and their cyclic permutations, g the golden
    # ratio, on the unit sphere; 20 faces counter-clockwise seen from outside
    g = (1 + math.sqrt(5)) / 2
    verts = [norm(v) for v in [(-1, g, 0), (1, g, 0), (-1, -g, 0), (1, -g, 0),
                               (0, -1, g), (0, 1, g), (0, -1, -g), (0, 1, -g),
                               (g, 0, -1), (g, 0, 1), (-g, 0, -1), (-g, 0, 1)]]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11),
             (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8),
             (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9),
             (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    with open("scenes/meshes/icosahedron.obj", "w") as o:
        o.write("# vkray: a regular icosahedron on the unit sphere, positions and faces only\n")
        o.writelines(f"v {x:.6f} {y:.6f} {z:.6f}\n" for x, y, z in verts)
        o.writelines(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in faces)


if __name__ == "__main__":
    write_knot()
    write_blob()
    write_icosahedron()
