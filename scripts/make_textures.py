#!/usr/bin/env python3
"""Writes the image textures of scenes/features/textures.json into scenes/textures/.

Every image is computed here (Python 3, standard library only) and written as
an 8-bit RGB PNG through zlib, so the repository holds no image of unknown
origin. Run from anywhere:  python3 scripts/make_textures.py
The output is deterministic; the generated files are committed.

  planet.png        128 x 64  a lat-long "planet": value-noise continents, oceans, ice caps (sRGB)
  tiles.png          64 x 64  coloured tiles with an "F" that shows orientation (sRGB)
  dimples_normal.png 64 x 64  tangent-space normal map of 4 x 4 hemispherical dimples (linear)
  bricks_height.png  64 x 64  height map of bricks and mortar grooves (linear)
  sky_latlong.png   256 x 128 lat-long sky: gradient, a sun, hills on the horizon (sRGB)
  lattice_alpha.png  64 x 64  RGBA: a wooden lattice with a leaf in each cell, alpha 0 in the gaps
                              (straight alpha; scenes/gltf/alpha_mask.gltf, alpha masks)
  sun_sky.hdr        64 x 32  lat-long HDR sky (Radiance RGBE, linear): a blue gradient, a dark
                              ground and a sun of radiance 6 (10 x the sky), 5 degrees wide, fading out by 25 (scenes/parity/path-env-latlong.json)
"""
import math
import os
import struct
import zlib

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenes", "textures")


def write_png(path, width, height, pixel):
    """pixel(x, y) -> (r, g, b) or (r, g, b, a) floats in [0, 1], y = 0 the TOP row
    (every pixel the same length: 8-bit RGB or, with alpha, 8-bit RGBA)."""
    channels = len(pixel(0, 0))
    rows = bytearray()
    for y in range(height):
        rows.append(0)  # filter: none
        for x in range(width):
            for c in pixel(x, y):
                rows.append(max(0, min(255, int(round(c * 255.0)))))

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    colour_type = 6 if channels == 4 else 2  # 8-bit RGBA or RGB
    header = struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
    png += chunk(b"IDAT", zlib.compress(bytes(rows), 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def write_hdr(path, width, height, pixel):
    """pixel(x, y) -> (r, g, b) linear floats >= 0, y = 0 the TOP row; Radiance RGBE
    (Ward, "Real Pixels", Graphics Gems II, 1991), each scanline in the adaptive run-length
    form as literal runs of at most 128 bytes."""
    out = bytearray(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n")
    out += f"-Y {height} +X {width}\n".encode()
    for y in range(height):
        rgbe = []
        for x in range(width):
            r, g, b = pixel(x, y)
            m = max(r, g, b)
            if m < 1e-32:
                rgbe.append((0, 0, 0, 0))
                continue
            mantissa, exponent = math.frexp(m)  # m = mantissa 2^exponent, mantissa in [0.5, 1)
            scale = mantissa * 256.0 / m
            rgbe.append((int(r * scale), int(g * scale), int(b * scale), exponent + 128))
        out += bytes((2, 2, width >> 8, width & 255))
        for c in range(4):
            channel = bytes(p[c] for p in rgbe)
            for start in range(0, width, 128):
                run = channel[start:start + 128]
                out.append(len(run))
                out += run
    with open(path, "wb") as f:
        f.write(bytes(out))


def srgb_encode(c):
    c = max(0.0, min(1.0, c))
    return 12.92 * c if c <= 0.0031308 else 1.055 * c ** (1 / 2.4) - 0.055


def lerp(a, b, t):
    return tuple(x + (y - x) * t for x, y in zip(a, b))


def hash2(ix, iy, seed):
    h = (ix * 374761393 + iy * 668265263 + seed * 2147483647) & 0xFFFFFFFF
    h = ((h ^ (h >> 13)) * 1274126177) & 0xFFFFFFFF
    return ((h ^ (h >> 16)) & 0xFFFF) / 65535.0


def value_noise(x, y, period_x, seed):
    """Smooth value noise, periodic in x with period_x cells."""
    ix, iy = math.floor(x), math.floor(y)
    fx, fy = x - ix, y - iy
    sx, sy = fx * fx * (3 - 2 * fx), fy * fy * (3 - 2 * fy)
    v = [[hash2((ix + i) % period_x, iy + j, seed) for i in (0, 1)] for j in (0, 1)]
    return (v[0][0] * (1 - sx) + v[0][1] * sx) * (1 - sy) + (v[1][0] * (1 - sx) + v[1][1] * sx) * sy


def fractal(x, y, period_x, seed, octaves=4):
    total, weight, norm = 0.0, 1.0, 0.0
    for k in range(octaves):
        total += weight * value_noise(x * 2 ** k, y * 2 ** k, period_x * 2 ** k, seed + k)
        norm += weight
        weight *= 0.5
    return total / norm


def planet(x, y):
    w, h = 128, 64
    lat = 0.5 - (y + 0.5) / h  # +0.5 at the top
    n = fractal(x / w * 8, y / h * 4, 8, 7)
    if abs(lat) > 0.42:
        linear = (0.9, 0.92, 0.95)  # ice caps
    elif n > 0.52:
        linear = lerp((0.10, 0.35, 0.06), (0.45, 0.32, 0.12), min(1.0, (n - 0.52) * 5))
    else:
        linear = lerp((0.01, 0.04, 0.20), (0.03, 0.15, 0.45), n / 0.52)
    return tuple(srgb_encode(c) for c in linear)


F_SHAPE = ["#####", "#....", "####.", "#....", "#...."]


def tiles(x, y):
    tile = 16
    tx, ty = x // tile, y // tile
    palette = [(0.8, 0.2, 0.15), (0.95, 0.75, 0.2), (0.2, 0.55, 0.3), (0.2, 0.35, 0.8)]
    linear = palette[(tx + 2 * ty) % 4]
    lx, ly = x % tile, y % tile
    if lx == 0 or ly == 0:
        linear = (0.05, 0.05, 0.05)  # grout
    # an F in the top-left tile: reads upright when v runs up
    if tx == 0 and ty == 0 and 3 <= lx < 13 and 3 <= ly < 13:
        if F_SHAPE[(ly - 3) // 2][(lx - 3) // 2] == "#":
            linear = (1.0, 1.0, 1.0)
    return tuple(srgb_encode(c) for c in linear)


def dimples_normal(x, y):
    cell = 16
    # centred coordinates in [-1, 1] inside a cell; y of the image runs down, v up
    cx = ((x % cell) + 0.5) / cell * 2 - 1
    cy = -(((y % cell) + 0.5) / cell * 2 - 1)
    r2 = cx * cx + cy * cy
    radius = 0.8
    if r2 < radius * radius:
        # a spherical dent of radius `radius`: the normal leans toward the centre
        z = math.sqrt(radius * radius - r2)
        n = (cx, cy, z)
        n = (-n[0], -n[1], n[2])
        length = math.sqrt(sum(c * c for c in n))
        n = tuple(c / length for c in n)
    else:
        n = (0.0, 0.0, 1.0)
    return tuple(0.5 * c + 0.5 for c in n)


def bricks_height(x, y):
    brick_w, brick_h, mortar = 16, 8, 1
    row = y // brick_h
    offset = (brick_w // 2) * (row % 2)
    lx = (x + offset) % brick_w
    ly = y % brick_h
    if lx < mortar or ly < mortar:
        v = 0.0
    else:
        # bevelled edges: height rises over two texels
        edge = min(lx - mortar, brick_w - 1 - lx, ly - mortar, brick_h - 1 - ly)
        v = min(1.0, 0.5 + 0.25 * edge)
    return (v, v, v)


def sky_latlong(x, y):
    w, h = 256, 128
    u = (x + 0.5) / w
    v = 1 - (y + 0.5) / h  # 1 at the top
    elevation = (v - 0.5) * math.pi
    azimuth = (u - 0.5) * 2 * math.pi  # 0 straight ahead (-z)
    d = (math.cos(elevation) * math.sin(azimuth), math.sin(elevation), -math.cos(elevation) * math.cos(azimuth))
    sun = (0.4, 0.45, -0.8)
    length = math.sqrt(sum(c * c for c in sun))
    sun = tuple(c / length for c in sun)
    hills = 0.03 + 0.05 * fractal(u * 12, 0.5, 12, 3, 3)
    if elevation < hills:
        linear = lerp((0.05, 0.12, 0.04), (0.12, 0.25, 0.08), max(0.0, min(1.0, (elevation + 0.3) * 3)))
    else:
        t = min(1.0, elevation / (math.pi / 2))
        linear = lerp((0.75, 0.82, 0.95), (0.15, 0.3, 0.75), t ** 0.6)
        cos_sun = sum(a * b for a, b in zip(d, sun))
        if cos_sun > math.cos(math.radians(6)):
            linear = (1.0, 0.95, 0.8)
        else:
            glow = max(0.0, cos_sun) ** 40 * 0.5
            linear = tuple(min(1.0, c + glow) for c in linear)
    return tuple(srgb_encode(c) for c in linear)


def sun_sky(x, y):
    w, h = 64, 32
    u = (x + 0.5) / w
    v = 1 - (y + 0.5) / h  # 1 at the top
    elevation = (v - 0.5) * math.pi
    azimuth = (u - 0.5) * 2 * math.pi  # 0 straight ahead (-z)
    d = (math.cos(elevation) * math.sin(azimuth), math.sin(elevation), -math.cos(elevation) * math.cos(azimuth))
    sun = (-0.5, 0.6, -0.6)
    length = math.sqrt(sum(c * c for c in sun))
    sun = tuple(c / length for c in sun)
    cos_sun = sum(a * b for a, b in zip(d, sun))
    # a sun of radiance 6 out to 5 degrees, fading smoothly to the sky by 25:
    # the soft edge keeps the texel-to-texel contrast moderate, which a
    # bilinear lookup multiplies direction rounding by (lavapipe's sin and
    # cos are not the CPU's, and parity wants 1e-3)
    angle = math.degrees(math.acos(max(-1.0, min(1.0, cos_sun))))
    sun_weight = max(0.0, min(1.0, (25.0 - angle) / 20.0))
    sun_weight = sun_weight * sun_weight * (3 - 2 * sun_weight)
    if elevation < 0:
        sky = (0.08, 0.07, 0.06)
    else:
        t = min(1.0, elevation / (math.pi / 2))
        sky = lerp((0.9, 0.95, 1.1), (0.2, 0.35, 0.9), t ** 0.6)
        glow = max(0.0, cos_sun) ** 16 * 2.0
        sky = tuple(c + glow for c in sky)
    return tuple(0.5 * c for c in lerp(sky, (12.0, 11.0, 8.5), sun_weight))


def lattice_alpha(x, y):
    """Bars 4 texels wide every 16 (alpha 1), a round leaf of radius 5 in each
    cell (alpha 1), nothing between (alpha 0, colour black)."""
    cx, cy = x % 16, y % 16
    if cx < 4 or cy < 4:
        return (0.55, 0.35, 0.18, 1.0)  # wood (sRGB-encoded values)
    dx, dy = cx - 9.5, cy - 9.5
    if dx * dx + dy * dy <= 25.0:
        return (0.25, 0.6, 0.2, 1.0)  # leaf
    return (0.0, 0.0, 0.0, 0.0)


def main():
    os.makedirs(OUT, exist_ok=True)
    for name, w, h, f in [
        ("planet.png", 128, 64, planet),
        ("tiles.png", 64, 64, tiles),
        ("dimples_normal.png", 64, 64, dimples_normal),
        ("bricks_height.png", 64, 64, bricks_height),
        ("sky_latlong.png", 256, 128, sky_latlong),
        ("lattice_alpha.png", 64, 64, lattice_alpha),
    ]:
        path = os.path.join(OUT, name)
        write_png(path, w, h, f)
        print(os.path.relpath(path))
    path = os.path.join(OUT, "sun_sky.hdr")
    write_hdr(path, 64, 32, sun_sky)
    print(os.path.relpath(path))


if __name__ == "__main__":
    main()
