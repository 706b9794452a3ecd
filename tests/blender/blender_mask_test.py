#!/usr/bin/env python3
"""The Blender exporter against Blender itself (CTest label `blender`).

Builds a small scene with bpy (a floor, a rotated cube, a smooth sphere, a scaled torus, every light
type, a camera with a focal length and a sensor fit), exports it with tools/blender/vkray_export.py
(inline and as PLY), renders it with vkray, and compares the object mask with Blender's own render
from the same camera (Workbench, transparent film, no anti-aliasing): at least 99% of pixels must
agree. Also checks the exported values the mapping fixes (roughness to Phong exponent, light units).

Usage: blender_mask_test.py VKRAY_BINARY SOURCE_DIR WORK_DIR
Exits 77 (CTest's skip code) with a printed reason when Blender's Python module is absent.
"""
import json
import math
import os
import subprocess
import sys

SKIP = 77

try:
    import bpy
    import mathutils
except ImportError:
    print("SKIPPED: Blender's Python module (bpy) is not installed; `pip install bpy==5.0.1` "
          "(Python 3.11) to run this test")
    sys.exit(SKIP)

import numpy as np

vkray, source_dir, work = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(work, exist_ok=True)
sys.path.insert(0, os.path.join(source_dir, "tools", "blender"))
import vkray_export  # noqa: E402

WIDTH, HEIGHT = 160, 120
failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def principled(name, color, metallic=0.0, roughness=0.5, emission=None):
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    node = mat.node_tree.nodes["Principled BSDF"]
    node.inputs["Base Color"].default_value = (*color, 1)
    node.inputs["Metallic"].default_value = metallic
    node.inputs["Roughness"].default_value = roughness
    if emission:
        node.inputs["Emission Color"].default_value = (*emission, 1)
        node.inputs["Emission Strength"].default_value = 2.0
    return mat


def build_scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.resolution_x, scene.render.resolution_y = WIDTH, HEIGHT
    scene.render.resolution_percentage = 100
    bpy.ops.mesh.primitive_plane_add(size=8, location=(0, 0, 0))
    bpy.context.object.data.materials.append(principled("floor", (0.6, 0.6, 0.6), roughness=1.0))
    bpy.ops.mesh.primitive_cube_add(size=1.2, location=(-1.3, 0.4, 0.6), rotation=(0, 0, math.radians(30)))
    bpy.context.object.data.materials.append(principled("red", (0.8, 0.1, 0.1), roughness=0.25))
    bpy.ops.mesh.primitive_uv_sphere_add(radius=0.7, location=(0.9, -0.2, 0.7), segments=32, ring_count=16)
    bpy.ops.object.shade_smooth()
    bpy.context.object.data.materials.append(principled("gold", (1.0, 0.7, 0.2), metallic=1.0, roughness=0.1))
    bpy.ops.mesh.primitive_torus_add(location=(0.2, 1.6, 0.35), major_radius=0.6, minor_radius=0.2)
    bpy.context.object.scale = (1.3, 1.0, 1.0)
    bpy.context.object.data.materials.append(principled("glow", (0.1, 0.1, 0.1), emission=(1, 0.5, 0.2)))
    bpy.ops.object.light_add(type='POINT', location=(2, -2, 4))
    bpy.context.object.data.energy = 400
    bpy.ops.object.light_add(type='SUN', rotation=(math.radians(40), 0, math.radians(20)))
    bpy.context.object.data.energy = 2
    bpy.ops.object.light_add(type='SPOT', location=(-3, -3, 4), rotation=(math.radians(45), 0, math.radians(-45)))
    bpy.context.object.data.energy = 300
    bpy.context.object.data.spot_size = math.radians(60)
    bpy.context.object.data.spot_blend = 0.25
    bpy.ops.object.light_add(type='AREA', location=(0, 0, 5))
    bpy.context.object.data.energy = 200
    bpy.context.object.data.shape = 'RECTANGLE'
    bpy.context.object.data.size, bpy.context.object.data.size_y = 2.0, 1.0
    bpy.ops.object.camera_add(location=(5.5, -6.5, 4.2))
    cam = bpy.context.object
    direction = mathutils.Vector((0, 0.3, 0.5)) - cam.location
    cam.rotation_euler = direction.to_track_quat('-Z', 'Y').to_euler()
    cam.data.lens = 40
    cam.data.sensor_fit = 'HORIZONTAL'
    scene.camera = cam
    world = bpy.data.worlds.new("world")
    world.color = (0.05, 0.05, 0.08)
    scene.world = world
    return scene


def read_image(path):
    """The image's RGBA pixels through Blender's own image reader (rows bottom-up, as Blender keeps them)."""
    image = bpy.data.images.load(path, check_existing=False)
    w, h = image.size
    pixels = np.empty(w * h * 4, dtype=np.float32)
    image.pixels.foreach_get(pixels)
    bpy.data.images.remove(image)
    return pixels.reshape(h, w, 4)


def blender_mask(scene):
    """Blender's own render of the object mask: Workbench, transparent film, one sample at each pixel."""
    scene.render.engine = 'BLENDER_WORKBENCH'
    scene.display.render_aa = 'OFF'
    scene.render.film_transparent = True
    scene.render.image_settings.file_format = 'OPEN_EXR'
    path = os.path.join(work, "blender.exr")
    scene.render.filepath = path
    bpy.ops.render.render(write_still=True)
    return read_image(path)[:, :, 3] > 0.5


def vkray_mask(scene_json, tag):
    out = os.path.join(work, f"vkray-{tag}.png")
    cmd = [vkray, "render", scene_json, "-o", out, "--integrator", "normals", "--spp", "1",
           "--width", str(WIDTH), "--height", str(HEIGHT)]
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode != 0:
        print(run.stdout, run.stderr)
        raise SystemExit(f"vkray failed ({run.returncode}): {' '.join(cmd)}")
    return read_image(out)[:, :, :3].sum(axis=2) > 0


def render_preview(scene_json):
    """The path-traced image, for looking at."""
    out = os.path.join(work, "vkray-path.png")
    run = subprocess.run([vkray, "render", scene_json, "-o", out, "--spp", "16"], capture_output=True, text=True)
    check(run.returncode == 0, f"path-traced render of the export exits 0 ({run.stderr.strip()[-200:]})")


def check_mapping(doc):
    mats = doc["materials"]
    check(abs(mats["red"]["shininess"] - (2 / 0.25 ** 2 - 2)) < 1e-3, "roughness 0.25 gives exponent 2/r² − 2 = 30")
    check(mats["floor"]["shininess"] == 2, "roughness 1 gives the minimum exponent 2")
    check(mats["gold"]["shininess"] == 198, "roughness 0.1 gives 198")
    check(mats["gold"]["bsdf"] == "metallic_roughness" and mats["gold"]["metallic"] == 1, "metallic maps")
    check(mats["glow"]["emission"] == [2, 1, 0.4], "emission is colour × strength")
    types = sorted(light["type"] for light in doc["lights"])
    check(types == ["directional", "point", "spot"], f"lights exported: {types}")
    point = next(light for light in doc["lights"] if light["type"] == "point")
    check(abs(point["intensity"][0] - 400 / (4 * math.pi)) < 1e-4, "point intensity = P / 4π")
    spot = next(light for light in doc["lights"] if light["type"] == "spot")
    check(abs(spot["outer_angle"] - 30) < 1e-4 and abs(spot["inner_angle"] - 22.5) < 1e-4,
          "spot half-angles from spot_size and spot_blend")
    area = [s for s in doc["shapes"] if s["type"] == "quad"]
    check(len(area) == 1, "the area light is an emissive quad")
    radiance = doc["materials"][area[0]["material"]]["emission"][0]
    check(abs(radiance - 200 / (math.pi * 2.0)) < 1e-3, "area radiance = P / (π A)")
    cam = doc["camera"]
    check(cam["focal_length_mm"] == 40 and cam["sensor_fit"] == "horizontal" and cam["resolution"] == [160, 120],
          "camera lens, sensor fit and resolution")


def main():
    scene = build_scene()
    reference = blender_mask(scene)
    for tag, use_ply in (("inline", False), ("ply", True)):
        path = os.path.join(work, tag, "scene.json")
        warnings = vkray_export.export_scene(path, use_ply, scene)
        check(not warnings, f"{tag}: export without warnings {warnings}")
        with open(path) as f:
            doc = json.load(f)
        if tag == "inline":
            check_mapping(doc)
        else:
            check(all("file" in m for m in doc["meshes"].values()), "ply: every mesh is a PLY file")
        # (the area light's emissive quad lies above the camera's view, where Blender draws nothing)
        mask = vkray_mask(path, tag)
        agree = float((mask == reference).mean())
        print(f"{tag}: {agree * 100:.2f}% of {WIDTH}x{HEIGHT} pixels agree "
              f"(vkray {mask.sum()} object pixels, Blender {reference.sum()})")
        check(agree >= 0.99, f"{tag}: ≥ 99% of pixels agree with Blender's mask")
        check(reference.sum() > 0.3 * WIDTH * HEIGHT, "the objects fill a good part of the frame")
    render_preview(os.path.join(work, "inline", "scene.json"))
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
