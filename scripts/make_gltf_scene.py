#!/usr/bin/env python3
"""Writes scenes/gltf/materials.gltf and materials.bin: a small glTF 2.0 scene
of the importer's features (docs/gltf.md) for the parity tests and the README;
and scenes/gltf/alpha_mask.gltf and alpha_mask.bin: a lattice with leaves,
alphaMode MASK over scenes/textures/lattice_alpha.png, in front of a wall and
lit by a sun, so that the holes show the wall and cast light on the floor.

A floor with a base colour texture times a factor, a back wall with a
metallic-roughness texture and a normal map, a box drawn by two nodes (one
mesh, instanced), an emissive panel with KHR_materials_emissive_strength, a
KHR_lights_punctual point light and a perspective camera. Textures come from
scenes/textures/. Run from anywhere: python3 scripts/make_gltf_scene.py
"""
import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "scenes", "gltf")


class Buffer:
    def __init__(self):
        self.data = bytearray()
        self.views = []
        self.accessors = []

    def add(self, fmt, values, count, type_, component, minmax=False):
        while len(self.data) % 4:
            self.data.append(0)
        offset = len(self.data)
        self.data += struct.pack("<" + fmt * len(values), *values)
        self.views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(self.data) - offset})
        accessor = {"bufferView": len(self.views) - 1, "componentType": component,
                    "count": count, "type": type_}
        if minmax:
            n = len(values) // count
            accessor["min"] = [min(values[i::n]) for i in range(n)]
            accessor["max"] = [max(values[i::n]) for i in range(n)]
        self.accessors.append(accessor)
        return len(self.accessors) - 1


def quad_mesh(buf, corners, normal, uv_scale):
    """Two triangles over four corners (counter-clockwise seen from `normal`)."""
    positions = [c for corner in corners for c in corner]
    normals = list(normal) * 4
    uvs = [0, uv_scale, uv_scale, uv_scale, uv_scale, 0, 0, 0]  # glTF v runs down the image
    return {"POSITION": buf.add("f", positions, 4, "VEC3", 5126, True),
            "NORMAL": buf.add("f", normals, 4, "VEC3", 5126),
            "TEXCOORD_0": buf.add("f", uvs, 4, "VEC2", 5126)}, buf.add("H", [0, 1, 2, 0, 2, 3], 6, "SCALAR", 5123)


def box_mesh(buf):
    positions, normals, indices = [], [], []
    for axis in range(3):
        for sign in (-1, 1):
            n = [0, 0, 0]
            n[axis] = sign
            u = [0, 0, 0]
            u[(axis + 1) % 3] = 1
            v = [0, 0, 0]
            v[(axis + 2) % 3] = 1
            base = len(positions) // 3
            for du, dv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                positions += [0.5 * (n[i] + du * u[i] + dv * v[i]) for i in range(3)]
                normals += n
            tri = [0, 1, 2, 0, 2, 3] if sign > 0 else [0, 2, 1, 0, 3, 2]
            indices += [base + t for t in tri]
    return {"POSITION": buf.add("f", positions, 24, "VEC3", 5126, True),
            "NORMAL": buf.add("f", normals, 24, "VEC3", 5126)}, buf.add("H", indices, 36, "SCALAR", 5123)


def write(name, model, buf):
    model["buffers"] = [{"uri": name + ".bin", "byteLength": len(buf.data)}]
    model["bufferViews"] = buf.views
    model["accessors"] = buf.accessors
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, name + ".bin"), "wb") as f:
        f.write(buf.data)
    with open(os.path.join(OUT, name + ".gltf"), "w") as f:
        f.write(json.dumps(model, indent=2, ensure_ascii=False) + "\n")


def alpha_mask_scene():
    buf = Buffer()
    floor = quad_mesh(buf, [(-3, 0, 3), (3, 0, 3), (3, 0, -3), (-3, 0, -3)], (0, 1, 0), 1)
    wall = quad_mesh(buf, [(-3, 0, -1.5), (3, 0, -1.5), (3, 4.5, -1.5), (-3, 4.5, -1.5)], (0, 0, 1), 1)
    lattice = quad_mesh(buf, [(-1, 0, 0), (1, 0, 0), (1, 2, 0), (-1, 2, 0)], (0, 0, 1), 2)
    meshes = []
    for name, (attributes, indices), material in (("floor", floor, 0), ("wall", wall, 1),
                                                  ("lattice", lattice, 2)):
        meshes.append({"name": name, "primitives": [
            {"attributes": attributes, "indices": indices, "material": material}]})
    # the sun shines down and towards the wall, from the camera's left
    sun = [math.radians(-40), math.radians(-25)]  # pitch, yaw of the light's -z
    qx = [math.sin(sun[0] / 2), 0, 0, math.cos(sun[0] / 2)]
    qy = [0, math.sin(sun[1] / 2), 0, math.cos(sun[1] / 2)]
    # q = qy * qx (yaw after pitch)
    sun_rotation = [qy[3] * qx[0], qy[1] * qx[3], -qy[1] * qx[0], qy[3] * qx[3]]
    model = {
        "asset": {"version": "2.0", "generator": "vkray scripts/make_gltf_scene.py"},
        "extensionsUsed": ["KHR_lights_punctual"],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"name": "sun", "type": "directional", "color": [1, 0.95, 0.9], "intensity": 3}]}},
        "scene": 0,
        "scenes": [{"nodes": [0, 1, 2, 3, 4]}],
        "nodes": [
            {"name": "floor", "mesh": 0},
            {"name": "wall", "mesh": 1},
            {"name": "lattice", "mesh": 2, "translation": [0, 0.2, 0]},
            {"name": "sun", "rotation": sun_rotation,
             "extensions": {"KHR_lights_punctual": {"light": 0}}},
            {"name": "camera", "camera": 0, "translation": [0, 1.4, 4.2],
             "rotation": [-math.sin(math.radians(6) / 2), 0, 0, math.cos(math.radians(6) / 2)]},
        ],
        "cameras": [{"name": "front", "type": "perspective",
                     "perspective": {"yfov": math.radians(45), "znear": 0.1}}],
        "meshes": meshes,
        "materials": [
            {"name": "floor", "pbrMetallicRoughness": {
                "baseColorFactor": [0.7, 0.7, 0.7, 1], "metallicFactor": 0, "roughnessFactor": 1}},
            {"name": "wall", "pbrMetallicRoughness": {
                "baseColorFactor": [0.7, 0.2, 0.15, 1], "metallicFactor": 0, "roughnessFactor": 1}},
            {"name": "lattice", "alphaMode": "MASK", "alphaCutoff": 0.5, "doubleSided": True,
             "pbrMetallicRoughness": {
                 "baseColorFactor": [1, 1, 1, 1], "baseColorTexture": {"index": 0},
                 "metallicFactor": 0, "roughnessFactor": 0.8}},
        ],
        "samplers": [{"magFilter": 9729, "wrapS": 10497, "wrapT": 10497}],
        "images": [{"uri": "../textures/lattice_alpha.png"}],
        "textures": [{"source": 0, "sampler": 0}],
    }
    write("alpha_mask", model, buf)


def materials_scene():
    buf = Buffer()
    floor = quad_mesh(buf, [(-2, 0, 2), (2, 0, 2), (2, 0, -2), (-2, 0, -2)], (0, 1, 0), 2)
    wall = quad_mesh(buf, [(-2, 0, -2), (2, 0, -2), (2, 3, -2), (-2, 3, -2)], (0, 0, 1), 1)
    panel = quad_mesh(buf, [(-0.5, 0, 0), (0.5, 0, 0), (0.5, 0.4, 0), (-0.5, 0.4, 0)], (0, 0, 1), 1)
    box = box_mesh(buf)
    meshes = []
    for name, (attributes, indices), material in (("floor", floor, 0), ("wall", wall, 1),
                                                  ("panel", panel, 2), ("box", box, 3)):
        meshes.append({"name": name, "primitives": [
            {"attributes": attributes, "indices": indices, "material": material}]})
    angle = math.radians(30)
    model = {
        "asset": {"version": "2.0", "generator": "vkray scripts/make_gltf_scene.py"},
        "extensionsUsed": ["KHR_lights_punctual", "KHR_materials_emissive_strength"],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"name": "lamp", "type": "point", "color": [1, 0.9, 0.8], "intensity": 12}]}},
        "scene": 0,
        "scenes": [{"nodes": [0, 1, 2, 3, 4, 5, 6]}],
        "nodes": [
            {"name": "floor", "mesh": 0},
            {"name": "wall", "mesh": 1},
            {"name": "panel", "mesh": 2, "translation": [0.8, 1.6, -1.95]},
            {"name": "box", "mesh": 3, "translation": [-0.7, 0.5, -0.4],
             "rotation": [0, math.sin(angle / 2), 0, math.cos(angle / 2)]},
            {"name": "small box", "mesh": 3, "translation": [0.8, 0.25, 0.3],
             "scale": [0.5, 0.5, 0.5]},
            {"name": "lamp", "translation": [0.5, 2.5, 1.5],
             "extensions": {"KHR_lights_punctual": {"light": 0}}},
            {"name": "camera", "camera": 0, "translation": [0, 1.5, 4.5],
             "rotation": [-math.sin(math.radians(10) / 2), 0, 0, math.cos(math.radians(10) / 2)]},
        ],
        "cameras": [{"name": "front", "type": "perspective",
                     "perspective": {"yfov": math.radians(50), "znear": 0.1}}],
        "meshes": meshes,
        "materials": [
            {"name": "tiles", "pbrMetallicRoughness": {
                "baseColorFactor": [0.9, 0.8, 0.7, 1], "baseColorTexture": {"index": 0},
                "metallicFactor": 0, "roughnessFactor": 0.7}},
            {"name": "dimpled metal", "pbrMetallicRoughness": {
                "baseColorFactor": [0.8, 0.7, 0.5, 1], "metallicFactor": 1, "roughnessFactor": 0.6,
                "metallicRoughnessTexture": {"index": 1}},
             "normalTexture": {"index": 2}},
            {"name": "panel", "pbrMetallicRoughness": {"baseColorFactor": [0, 0, 0, 1]},
             "emissiveFactor": [1, 0.5, 0.2],
             "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}}},
            {"name": "red plastic", "pbrMetallicRoughness": {
                "baseColorFactor": [0.7, 0.1, 0.1, 1], "metallicFactor": 0, "roughnessFactor": 0.3}},
        ],
        "samplers": [{"magFilter": 9729, "wrapS": 10497, "wrapT": 10497},
                     {"magFilter": 9728, "wrapS": 33071, "wrapT": 33071}],
        "images": [{"uri": "../textures/tiles.png"}, {"uri": "../textures/bricks_height.png"},
                   {"uri": "../textures/dimples_normal.png"}],
        "textures": [{"source": 0, "sampler": 0}, {"source": 1, "sampler": 1},
                     {"source": 2, "sampler": 0}],
    }
    write("materials", model, buf)


def main():
    materials_scene()
    alpha_mask_scene()


if __name__ == "__main__":
    main()
