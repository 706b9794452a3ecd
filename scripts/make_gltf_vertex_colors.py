#!/usr/bin/env python3
"""Writes scenes/gltf/vertex-colors.gltf: a small glTF 2.0 scene whose mesh
primitives carry COLOR_0 in each form the specification allows (section
3.7.2.1), in one buffer embedded as a base64 data URI, for the importer test
(tests/io/gltf_scene_test.cpp), the parity tests and the convert round trip.

  primitive 0, a floor quad: VEC4 normalized unsigned bytes (255, 128, 0 ...)
  primitive 1, an upright quad: VEC3 floats (red, green, blue, white corners)
  primitive 2, a triangle: VEC4 normalized unsigned shorts, with a base colour
               factor (0.5, 1, 1) to multiply
No camera and no light: the importer frames the bounds and adds a sky.
Run from anywhere: python3 scripts/make_gltf_vertex_colors.py
"""
import base64
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "scenes", "gltf", "vertex-colors.gltf")

data = bytearray()
views, accessors = [], []


def add(fmt, values, count, type_, component, normalized=False, minmax=False):
    while len(data) % 4:
        data.append(0)
    offset = len(data)
    data.extend(struct.pack("<" + fmt * len(values), *values))
    views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(data) - offset})
    accessor = {"bufferView": len(views) - 1, "componentType": component, "count": count, "type": type_}
    if normalized:
        accessor["normalized"] = True
    if minmax:
        n = len(values) // count
        accessor["min"] = [min(values[i::n]) for i in range(n)]
        accessor["max"] = [max(values[i::n]) for i in range(n)]
    accessors.append(accessor)
    return len(accessors) - 1


FLOAT, UBYTE, USHORT = 5126, 5121, 5123
quad = [0, 1, 2, 0, 2, 3]
floor = add("f", [-2, 0, 2, 2, 0, 2, 2, 0, -2, -2, 0, -2], 4, "VEC3", FLOAT, minmax=True)
floor_colors = add("B", [255, 128, 0, 255, 0, 255, 128, 255, 0, 0, 255, 255, 255, 255, 255, 64],
                   4, "VEC4", UBYTE, normalized=True)
wall = add("f", [-1.5, 0, -1, 1.5, 0, -1, 1.5, 2, -1, -1.5, 2, -1], 4, "VEC3", FLOAT, minmax=True)
wall_colors = add("f", [1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1], 4, "VEC3", FLOAT)
indices = add("H", quad, 6, "SCALAR", USHORT)
tri = add("f", [-0.5, 0.01, 0.5, 0.5, 0.01, 0.5, 0, 1, 0.2], 3, "VEC3", FLOAT, minmax=True)
tri_colors = add("H", [65535, 0, 0, 65535, 0, 65535, 0, 32768, 0, 0, 65535, 65535],
                 3, "VEC4", USHORT, normalized=True)

model = {
    "asset": {"version": "2.0", "generator": "scripts/make_gltf_vertex_colors.py"},
    "scene": 0,
    "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0, "name": "coloured"}],
    "materials": [{"name": "plain", "pbrMetallicRoughness": {"metallicFactor": 0, "roughnessFactor": 0.8}},
                  {"name": "cyan factor",
                   "pbrMetallicRoughness": {"baseColorFactor": [0.5, 1, 1, 1], "metallicFactor": 0,
                                            "roughnessFactor": 0.6}}],
    "meshes": [{"name": "coloured", "primitives": [
        {"attributes": {"POSITION": floor, "COLOR_0": floor_colors}, "indices": indices, "material": 0},
        {"attributes": {"POSITION": wall, "COLOR_0": wall_colors}, "indices": indices, "material": 0},
        {"attributes": {"POSITION": tri, "COLOR_0": tri_colors}, "material": 1}]}],
    "buffers": [{"byteLength": len(data),
                 "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(data)).decode()}],
    "bufferViews": views,
    "accessors": accessors,
}

with open(OUT, "w", encoding="utf-8") as f:
    f.write(json.dumps(model, indent=2) + "\n")
print("wrote", os.path.normpath(OUT))
