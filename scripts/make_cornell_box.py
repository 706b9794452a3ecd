#!/usr/bin/env python3
"""Writes scenes/cornell-box.json: the geometry, reflectances, area light and
camera of Mitsuba 3's mi.cornell_box(), path traced; and
scenes/cornell-box-whitted.json: the same box for the Whitted integrator, lit
by the same area light, which the Whitted integrator samples as an emitter
(shaders/lib/whitted_emitters.glsl), with soft shadows.

Mitsuba's shapes are unit primitives with to_world transforms; here they are
expanded into vkray's quads and triangle meshes. Run from the repository root.
"""
import json
import math
import re


def rotate_y(p, degrees):
    a = math.radians(degrees)
    c, s = math.cos(a), math.sin(a)
    x, y, z = p
    return [x * c + z * s, y, -x * s + z * c]


def cube_mesh(translate, degrees, scale):
    """Mitsuba's 'cube' ([-1, 1]^3) under translate * rotate_y * scale."""
    corners = [[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
    vertices = []
    for c in corners:
        p = rotate_y([c[i] * scale[i] for i in range(3)], degrees)
        vertices.append([round(p[i] + translate[i], 6) for i in range(3)])
    # corner index = 4 x + 2 y + z (0/1 for -1/+1); faces wound outwards
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    indices = []
    for a, b, c, d in faces:
        indices += [[a, b, c], [a, c, d]]
    return vertices, indices


def quad(corner, edge_u, edge_v, material):
    return {"type": "quad", "corner": corner, "edge_u": edge_u, "edge_v": edge_v,
            "material": material}


def main():
    white = [0.885809, 0.698859, 0.666422]
    green = [0.105421, 0.37798, 0.076425]
    red = [0.570068, 0.0430135, 0.0443706]

    def material(kd):
        return {"ambient": [round(0.1 * c, 6) for c in kd], "diffuse": kd}
    # mi.cornell_box()'s light: a rectangle [-1, 1]^2 under translate(0, 0.99,
    # 0.01) rotate(x, 90) scale(0.23, 0.19, 0.19), facing down, radiance below
    light = {"diffuse": white, "emission": [18.387, 13.9873, 6.75357]}

    shapes = [
        quad([-0.23, 0.99, -0.18], [0.46, 0, 0], [0, 0, 0.38], "light"),  # normal -y
        quad([-1, -1, -1], [0, 0, 2], [2, 0, 0], "white"),  # floor, normal +y
        quad([-1, 1, -1], [2, 0, 0], [0, 0, 2], "white"),   # ceiling, normal -y
        quad([-1, -1, -1], [2, 0, 0], [0, 2, 0], "white"),  # back, normal +z
        quad([1, -1, -1], [0, 2, 0], [0, 0, 2], "green"),   # right, normal -x
        quad([-1, -1, -1], [0, 0, 2], [0, 2, 0], "red"),    # left, normal +x
    ]
    for t, deg, s in (([0.335, -0.7, 0.38], -17, [0.3, 0.3, 0.3]),
                      ([-0.33, -0.4, -0.28], 18.25, [0.3, 0.61, 0.3])):
        v, i = cube_mesh(t, deg, s)
        shapes.append({"type": "mesh", "vertices": v, "indices": i, "material": "white"})

    # mi.cornell_box()'s sensor: look_at (0, 0, 3.9) -> origin, fov 39.3077 on
    # the smaller axis (vkray's fov is vertical: the same on a square film),
    # film 256 x 256
    scene = {
        "format": "vkray-scene",
        "version": 1,
        "camera": {"position": [0, 0, 3.9], "look_at": [0, 0, 0], "up": [0, 1, 0],
                   "fov": 39.3077, "resolution": [256, 256]},
        "background": [0, 0, 0],
        "ambient_light": [1, 1, 1],
        "materials": {"white": material(white), "green": material(green),
                      "red": material(red), "light": light},
        "shapes": shapes,
        # mi.cornell_box()'s film: hdrfilm with a Gaussian rfilter (stddev 0.5
        # px, radius 4 stddev); its path integrator's max_depth 8 (Mitsuba and
        # vkray count depth alike: 1 is the emitters seen directly)
        "render": {"spp": 256, "max_depth": 8, "integrator": "path", "seed": 0,
                   "filter": "gaussian", "filter_radius": 2, "gaussian_sigma": 0.5},
    }
    write(scene, "scenes/cornell-box.json")
    scene["render"] = {"spp": 16, "max_depth": 5, "integrator": "whitted", "seed": 0}
    write(scene, "scenes/cornell-box-whitted.json")


def write(scene, path):
    text = json.dumps(scene, indent=2)
    # one line per vector of numbers
    text = re.sub(r"\[\s+([-0-9.e,\s]+?)\s+\]",
                  lambda m: "[" + ", ".join(m.group(1).split()).replace(",,", ",") + "]", text)
    with open(path, "w") as f:
        f.write(text + "\n")


if __name__ == "__main__":
    main()
