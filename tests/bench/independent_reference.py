#!/usr/bin/env python3
"""An independent renderer of equation (7), for fitting a material to an image this editor did not
make: a ray-traced perfect unit sphere (not the editor's tessellated one) under the default scene's
camera (eye (0, 0, 4), 45 degrees) and two lights, Phong shading, linear or sRGB output, written as an
8-bit PNG with nothing but the standard library.

    independent_reference.py OUT.png SIZE Od_r,Od_g,Od_b kd Os_r,Os_g,Os_b ks n [srgb]
"""
import math, struct, sys, zlib

out, size = sys.argv[1], int(sys.argv[2])
Od = [float(v) for v in sys.argv[3].split(",")]
kd = float(sys.argv[4])
Os = [float(v) for v in sys.argv[5].split(",")]
ks, n = float(sys.argv[6]), float(sys.argv[7])
srgb = len(sys.argv) > 8 and sys.argv[8] == "srgb"
ka, Oa, la = 0.1, Od, [0.2, 0.2, 0.2]
lights = [((3.0, 3.0, 4.0), (1.0, 1.0, 1.0), (1.0, 1.0, 1.0)), ((-4.0, 1.0, 2.0), (0.3, 0.3, 0.4), (0.2, 0.2, 0.2))]
eye, background = (0.0, 0.0, 4.0), (0.1, 0.1, 0.12)

def dot(a, b): return sum(x * y for x, y in zip(a, b))
def sub(a, b): return [x - y for x, y in zip(a, b)]
def unit(a):
    length = math.sqrt(dot(a, a))
    return [x / length for x in a]
def encode(c):
    c = min(max(c, 0.0), 1.0)
    if not srgb: return c
    return 12.92 * c if c <= 0.0031308 else 1.055 * c ** (1 / 2.4) - 0.055

tan_half = math.tan(math.radians(45.0) / 2)
rows = []
for y in range(size):
    row = bytearray([0])
    for x in range(size):
        # The pixel centre's ray, camera looking down -z with +y up.
        d = unit([((x + 0.5) / size * 2 - 1) * tan_half, (1 - (y + 0.5) / size * 2) * tan_half, -1.0])
        b = dot(eye, d)
        disc = b * b - (dot(eye, eye) - 1.0)
        if disc < 0:
            colour = background
        else:
            t = -b - math.sqrt(disc)
            P = [e + t * v for e, v in zip(eye, d)]
            N, V = P, unit(sub(eye, P))
            colour = [ka * Oa[c] * la[c] for c in range(3)]
            for position, ld, ls in lights:
                L = unit(sub(position, P))
                LdotN = dot(L, N)
                if LdotN <= 0: continue
                R = [2 * LdotN * nc - lc for nc, lc in zip(N, L)]
                spec = max(dot(R, V), 0.0) ** n
                for c in range(3):
                    colour[c] += kd * Od[c] * ld[c] * LdotN + ks * Os[c] * ls[c] * spec
        row += bytes(int(round(encode(c) * 255)) for c in colour)
    rows.append(bytes(row))

def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
with open(out, "wb") as f:
    f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", size, size, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(b"".join(rows), 9)) + chunk(b"IEND", b""))
