#!/usr/bin/env python3
"""Writes the assets the scenes use (run once; the outputs are committed):
assets/ball.obj (UV sphere, radius 1), assets/cylinder.obj (radius 1, y from 0
to 1, closed at its ends), assets/ball.png (a two-colour panel pattern, so that spin shows),
assets/ground.png (a tiled grass-and-line texture). Standard library only."""
import math, os, struct, zlib

here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "assets")

def write_png(path, w, h, pixel):
    rows = bytearray()
    for y in range(h):
        rows.append(0)
        for x in range(w):
            rows.extend(pixel(x, y))
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xffffffff)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(bytes(rows), 9)) + chunk(b"IEND", b"")
    open(path, "wb").write(png)

def sphere_obj(path, slices=48, stacks=24):
    out = ["# swish ball: UV sphere of radius 1, %d x %d" % (slices, stacks)]
    for j in range(stacks + 1):
        v = j / stacks; th = v * math.pi
        for i in range(slices + 1):
            u = i / slices; ph = u * 2 * math.pi
            x, y, z = math.sin(th) * math.cos(ph), math.cos(th), math.sin(th) * math.sin(ph)
            out.append("v %.6f %.6f %.6f" % (x, y, z))
            out.append("vn %.6f %.6f %.6f" % (x, y, z))
            out.append("vt %.6f %.6f" % (u, 1 - v))
    def idx(i, j): return j * (slices + 1) + i + 1
    for j in range(stacks):
        for i in range(slices):
            a, b, c, d = idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)
            if j != 0: out.append("f %d/%d/%d %d/%d/%d %d/%d/%d" % (a, a, a, b, b, b, c, c, c))
            if j != stacks - 1: out.append("f %d/%d/%d %d/%d/%d %d/%d/%d" % (a, a, a, c, c, c, d, d, d))
    open(path, "w").write("\n".join(out) + "\n")

def cylinder_obj(path, slices=24):
    out = ["# swish frame part: cylinder of radius 1 along y from 0 to 1, %d sides" % slices]
    for i in range(slices + 1):
        u = i / slices; ph = u * 2 * math.pi
        x, z = math.cos(ph), math.sin(ph)
        for y in (0.0, 1.0):
            out.append("v %.6f %.6f %.6f" % (x, y, z)); out.append("vn %.6f 0 %.6f" % (x, z)); out.append("vt %.6f %.1f" % (u, y))
    for i in range(slices):
        a, b, c, d = 2 * i + 1, 2 * i + 2, 2 * i + 4, 2 * i + 3
        out.append("f %d/%d/%d %d/%d/%d %d/%d/%d" % (a, a, a, b, b, b, c, c, c))
        out.append("f %d/%d/%d %d/%d/%d %d/%d/%d" % (a, a, a, c, c, c, d, d, d))
    # Closed by a disc at each end (inside the frame's joints, so never seen):
    # a closed mesh has no open edge, so its coarser levels (render/mesh_lod)
    # may take sides away where the bar is drawn thin.
    n = 2 * (slices + 1)
    for y, ny in ((0.0, -1), (1.0, 1)):
        centre = n + 1
        out.append("v 0 %.1f 0" % y); out.append("vn 0 %d 0" % ny); out.append("vt 0.5 0.5")
        for i in range(slices + 1):
            ph = i / slices * 2 * math.pi
            x, z = math.cos(ph), math.sin(ph)
            out.append("v %.6f %.1f %.6f" % (x, y, z)); out.append("vn 0 %d 0" % ny)
            out.append("vt %.6f %.6f" % (0.5 + 0.5 * x, 0.5 + 0.5 * z))
        for i in range(slices):
            r0, r1 = centre + 1 + i, centre + 2 + i
            a, b = (r0, r1) if ny < 0 else (r1, r0)
            out.append("f %d/%d/%d %d/%d/%d %d/%d/%d" % (centre, centre, centre, a, a, a, b, b, b))
        n += slices + 2
    open(path, "w").write("\n".join(out) + "\n")

def ball_pixel(x, y, w=512, h=256):
    # Longitude-latitude panels alternating orange and white, with a dark seam.
    lon = x / w * 8; lat = y / h * 4
    seam = min(abs(lon - round(lon)), abs(lat - round(lat))) < 0.03
    if seam: return (40, 30, 30)
    return (235, 120, 30) if (int(lon) + int(lat)) % 2 == 0 else (245, 240, 230)

def ground_pixel(x, y, n=256):
    # Grass with noise, a slightly lighter line along two edges (tiles into a grid).
    h = (x * 374761393 + y * 668265263) & 0xffffffff
    h = ((h ^ (h >> 13)) * 1274126177) & 0xffffffff
    noise = (h & 0xff) / 255.0
    # A faint mowing stripe every tile, so the eye can read distance.
    g = 0.92 + 0.08 * noise
    if x < 3 or y < 3: g *= 1.18
    return (min(255, int(88 * g)), min(255, int(128 * g)), min(255, int(68 * g)))

if __name__ == "__main__":
    os.makedirs(here, exist_ok=True)
    sphere_obj(os.path.join(here, "ball.obj"))
    cylinder_obj(os.path.join(here, "cylinder.obj"))
    write_png(os.path.join(here, "ball.png"), 512, 256, ball_pixel)
    write_png(os.path.join(here, "ground.png"), 256, 256, ground_pixel)
