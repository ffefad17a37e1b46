#!/usr/bin/env python3
"""Writes the textured-plane t-test (Nori's <test type="ttest"> format), its mesh and texture.

textured-plane.xml   a textured diffuse floor (y = 0) lit by a point light of intensity I at the
                     camera's centre C, H = 1 above it; the camera looks straight down with fov
                     60 (t = tan 30). A film point maps uniformly to (a, b) in [-t, t]^2, the
                     floor point C + H (a, 0, b) seen at cos theta = (1 + a^2 + b^2)^-1/2, so
                     L = albedo / pi * I cos^3 theta / H^2 and the film's mean luminance is
                     I / (pi H^2 (2t)^2) * integral of lum(albedo) (1 + a^2 + b^2)^-3/2 da db.
                     A checkerboard is constant on rectangles, whose integral is the solid angle
                     F(a1, b1) - F(a0, b1) - F(a1, b0) + F(a0, b0), F = atan(a b / sqrt(1 + a^2
                     + b^2)); a bitmap is bilinear between its texel centres, integrated by
                     Gauss-Legendre quadrature on each piece (exact up to 1e-12 here).
                     tests/texture_test.cpp recomputes every reference from the loaded scene.
meshes/floor_uv.obj  the square [-2, 2]^2 at y = 0, normal +y, uv = (x / 4 + 1/2, z / 4 + 1/2)
textures/ramp.png    4 x 3 8-bit sRGB texels (decoded to linear by the loader)
"""
import math
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
LUM = (0.212671, 0.715160, 0.072169)
CENTRE = (0.3, 1.0, -0.2)  # camera and light; H = 1
INTENSITY = 4.0
FOV = 60.0
RAMP = [[(10, 200, 30), (240, 20, 90), (128, 128, 128), (0, 60, 255)],
        [(255, 255, 255), (5, 5, 5), (90, 180, 20), (200, 100, 0)],
        [(30, 30, 220), (160, 240, 200), (70, 0, 0), (250, 250, 10)]]


def write_png(path, rows):
    raw = b"".join(b"\0" + bytes(c for px in row for c in px) for row in rows)
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
    ihdr = struct.pack(">IIBBBBB", len(rows[0]), len(rows), 8, 2, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def srgb_to_linear(byte):
    e = byte / 255.0
    return e / 12.92 if e <= 0.04045 else ((e + 0.055) / 1.055) ** 2.4


def solid_angle(a0, a1, b0, b1):
    f = lambda a, b: math.atan(a * b / math.sqrt(1 + a * a + b * b))
    return f(a1, b1) - f(a0, b1) - f(a1, b0) + f(a0, b0)


def gauss_legendre(n):
    nodes = []
    for k in range(1, n + 1):
        x = math.cos(math.pi * (k - 0.25) / (n + 0.5))
        for _ in range(100):
            p0, p1 = 1.0, x
            for j in range(2, n + 1):
                p0, p1 = p1, ((2 * j - 1) * x * p1 - (j - 1) * p0) / j
            dp = n * (x * p1 - p0) / (x * x - 1)
            x -= p1 / dp
        nodes.append((x, 2 / ((1 - x * x) * dp * dp)))
    return nodes


T = math.tan(math.radians(FOV / 2))
# (a, b) -> uv: the floor point x = C.x + a, z = C.z + b (H = 1).
def u_of(a): return (CENTRE[0] + a) / 4 + 0.5
def v_of(b): return (CENTRE[2] + b) / 4 + 0.5


def checker_reference(scale, delta, lum1, lum2):
    # Cell i spans u in [scale (i + delta), scale (i + 1 + delta)); a = 4 (u - 1/2) - C.x.
    def cells(lo, hi, to_uv, s, d, c):
        out = []
        i = math.floor(to_uv(lo) / s - d)
        while True:
            u0, u1 = s * (i + d), s * (i + 1 + d)
            a0, a1 = max(lo, 4 * (u0 - 0.5) - c), min(hi, 4 * (u1 - 0.5) - c)
            if a0 >= hi: break
            if a1 > a0: out.append((i, a0, a1))
            i += 1
        return out
    total = 0.0
    for i, a0, a1 in cells(-T, T, u_of, scale[0], delta[0], CENTRE[0]):
        for j, b0, b1 in cells(-T, T, v_of, scale[1], delta[1], CENTRE[2]):
            total += (lum1 if (i + j) % 2 == 0 else lum2) * solid_angle(a0, a1, b0, b1)
    return INTENSITY / (math.pi * 4 * T * T) * total


def bitmap_reference(uv_scale, uv_offset, lum_texels):
    h, w = len(lum_texels), len(lum_texels[0])
    def tex(u, v):
        s = u / uv_scale[0] - uv_offset[0]
        t = v / uv_scale[1] - uv_offset[1]
        x = (s - math.floor(s)) * w - 0.5
        y = (1 - (t - math.floor(t))) * h - 0.5
        x0, y0 = math.floor(x), math.floor(y)
        fx, fy = x - x0, y - y0
        at = lambda i, j: lum_texels[j % h][i % w]
        return ((1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
                fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1)))
    # Breakpoints: texel centres (s = (x + 0.5) / w + k), mapped back to a and b.
    def breaks(lo, hi, to_uv, scale, offset, n, flip, c):
        pts = {lo, hi}
        s_lo, s_hi = sorted((to_uv(lo) / scale - offset, to_uv(hi) / scale - offset))
        for k in range(math.floor(s_lo) - 1, math.ceil(s_hi) + 1):
            for x in range(n):
                s = k + ((1 - (x + 0.5) / n) if flip else (x + 0.5) / n)
                a = 4 * (scale * (s + offset) - 0.5) - c
                if lo < a < hi: pts.add(a)
        return sorted(pts)
    gl = gauss_legendre(24)
    total = 0.0
    aa = breaks(-T, T, u_of, uv_scale[0], uv_offset[0], w, False, CENTRE[0])
    bb = breaks(-T, T, v_of, uv_scale[1], uv_offset[1], h, True, CENTRE[2])
    for a0, a1 in zip(aa, aa[1:]):
        for b0, b1 in zip(bb, bb[1:]):
            for xa, wa in gl:
                a = 0.5 * (a0 + a1) + 0.5 * (a1 - a0) * xa
                for xb, wb in gl:
                    b = 0.5 * (b0 + b1) + 0.5 * (b1 - b0) * xb
                    g = (1 + a * a + b * b) ** -1.5
                    total += wa * wb * 0.25 * (a1 - a0) * (b1 - b0) * tex(u_of(a), v_of(b)) * g
    return INTENSITY / (math.pi * 4 * T * T) * total


def scene(integrator, texture):
    c = "%g, %g, %g" % CENTRE
    power = INTENSITY * 4 * math.pi
    return f"""	<scene>
		<integrator type="{integrator}"/>
		<camera type="perspective">
			<transform name="toWorld"><lookat origin="{c}" target="{CENTRE[0]:g}, 0, {CENTRE[2]:g}" up="0, 0, 1"/></transform>
			<float name="fov" value="{FOV:g}"/>
			<integer name="width" value="4"/>
			<integer name="height" value="4"/>
		</camera>
		<mesh type="obj">
			<string name="filename" value="meshes/floor_uv.obj"/>
			<bsdf type="diffuse">
				{texture}
			</bsdf>
		</mesh>
		<emitter type="point">
			<point name="position" value="{c}"/>
			<color name="power" value="{power:.12g}, {power:.12g}, {power:.12g}"/>
		</emitter>
	</scene>
"""


def main():
    with open(os.path.join(HERE, "meshes", "floor_uv.obj"), "w") as f:
        f.write("# floor [-2,2]^2, normal +y, uv = (x/4 + 1/2, z/4 + 1/2) (generated by make_texture_tests.py)\n")
        for x, z in ((-2, -2), (-2, 2), (2, 2), (2, -2)):
            f.write("v %d 0 %d\n" % (x, z))
        for x, z in ((-2, -2), (-2, 2), (2, 2), (2, -2)):
            f.write("vt %g %g\n" % (x / 4 + 0.5, z / 4 + 0.5))
        f.write("f 1/1 2/2 3/3 4/4\n")
    write_png(os.path.join(HERE, "textures", "ramp.png"), RAMP)

    lum = lambda c: sum(w * x for w, x in zip(LUM, c))
    c1, c2 = (0.8, 0.3, 0.1), (0.1, 0.5, 0.9)
    checker = ('<texture type="checkerboard_color" name="albedo"><point name="delta" value="0.35, 0.2"/>'
               '<vector name="scale" value="0.22, 0.3"/><color name="value1" value="0.8, 0.3, 0.1"/>'
               '<color name="value2" value="0.1, 0.5, 0.9"/></texture>')
    grey = ('<texture type="checkerboard_float" name="albedo"><point name="delta" value="-0.25, 0.6"/>'
            '<vector name="scale" value="0.15, 0.3"/><float name="value1" value="0.2"/>'
            '<float name="value2" value="0.9"/></texture>')
    bitmap = ('<texture type="bitmap" name="albedo"><string name="filename" value="textures/ramp.png"/>'
              '<vector name="uvScale" value="0.15, 0.2"/><vector name="uvOffset" value="0.1, 0.3"/></texture>')
    ref_checker = checker_reference((0.22, 0.3), (0.35, 0.2), lum(c1), lum(c2))
    ref_grey = checker_reference((0.15, 0.3), (-0.25, 0.6), 0.2, 0.9)
    lum_texels = [[lum(tuple(srgb_to_linear(b) for b in px)) for px in row] for row in RAMP]
    ref_bitmap = bitmap_reference((0.15, 0.2), (0.1, 0.3), lum_texels)
    cases = [("direct", checker, ref_checker), ("path_mis", checker, ref_checker),
             ("direct", grey, ref_grey), ("path_ems", bitmap, ref_bitmap)]
    with open(os.path.join(HERE, "textured-plane.xml"), "w") as f:
        f.write('<?xml version="1.0" encoding="utf-8"?>\n<!-- Textures on a diffuse floor under a point light '
                '(generated by make_texture_tests.py,\n     which gives the derivation; '
                'tests/texture_test.cpp recomputes the references). Cases:\n     a checkerboard_color '
                '(direct and path_mis), a checkerboard_float (direct), a bitmap (path_ems). -->\n')
        f.write('<test type="ttest">\n\t<string name="references" value="%s"/>\n' %
                ", ".join("%.9f" % r for _, _, r in cases))
        for integrator, texture, _ in cases:
            f.write(scene(integrator, texture))
        f.write("</test>\n")


if __name__ == "__main__":
    main()
