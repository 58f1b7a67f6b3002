#!/usr/bin/env python3
"""Writes the low-poly aircraft the chase and tower views draw:
aircraft/navion.obj (Ryan/North American Navion: low wing, one propeller,
tricycle gear) and aircraft/helicopter.obj (a Lynx-like light helicopter:
pod, tail boom, four-blade main rotor, tail rotor, skids).

Conventions of src/render/aircraft_model.h: body axes (x forward, y right,
z down), feet, origin at the c.g., vertex colours ("v x y z r g b").

Navion dimensions: span 33.4 ft (the SAD), fin top 8.5 ft above the ground,
88 in propeller, gear points of aircraft/navion_gear.toml (nose wheel x 6.2,
mains x -1.1 y +-4.3, tire contact z 4.2, tail cone near x -16.5); length
27.3 ft (Navion A, Jane's). Lynx: rotor 42 ft, length 39.1 ft fuselage
~ 33 ft (Jane's).

    python3 scripts/make_aircraft_models.py     # rewrites both files
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "aircraft")


class Mesh:
    def __init__(self):
        self.v = []  # (x, y, z, r, g, b)
        self.f = []  # 1-based vertex index tuples

    def vert(self, p, c):
        self.v.append((p[0], p[1], p[2], c[0], c[1], c[2]))
        return len(self.v)

    def quad(self, a, b, c, d):
        self.f.append((a, b, c, d))

    def tri(self, a, b, c):
        self.f.append((a, b, c))

    def loft(self, sections, colour, cap_start=True, cap_end=True):
        """sections: list of rings (same point count), each a list of (x,y,z)."""
        rings = [[self.vert(p, colour) for p in ring] for ring in sections]
        n = len(rings[0])
        for a, b in zip(rings, rings[1:]):
            for i in range(n):
                j = (i + 1) % n
                self.quad(a[i], a[j], b[j], b[i])
        if cap_start:
            centre = [sum(p[k] for p in sections[0]) / n for k in range(3)]
            c = self.vert(centre, colour)
            for i in range(n):
                self.tri(c, rings[0][(i + 1) % n], rings[0][i])
        if cap_end:
            centre = [sum(p[k] for p in sections[-1]) / n for k in range(3)]
            c = self.vert(centre, colour)
            for i in range(n):
                self.tri(c, rings[-1][i], rings[-1][(i + 1) % n])

    def box(self, centre, half, colour):
        cx, cy, cz = centre
        hx, hy, hz = half
        ring = lambda x: [(x, cy - hy, cz - hz), (x, cy + hy, cz - hz), (x, cy + hy, cz + hz), (x, cy - hy, cz + hz)]
        self.loft([ring(cx + hx), ring(cx - hx)], colour)

    def wheel(self, centre, radius, width, colour, n=10):
        cx, cy, cz = centre
        ring = lambda y: [(cx + radius * math.cos(2 * math.pi * k / n), y, cz + radius * math.sin(2 * math.pi * k / n))
                          for k in range(n)]
        self.loft([ring(cy - width / 2), ring(cy + width / 2)], colour)

    def strut(self, top, bottom, r, colour, n=6):
        (x0, y0, z0), (x1, y1, z1) = top, bottom
        ring = lambda x, y, z: [(x + r * math.cos(2 * math.pi * k / n), y + r * math.sin(2 * math.pi * k / n), z)
                                for k in range(n)]
        self.loft([ring(x0, y0, z0), ring(x1, y1, z1)], colour)

    def surface(self, root, tip, colour, thickness=0.12):
        """A tapered lifting surface between two chord lines.
        root/tip: (x_leading_edge, y, z, chord, axis) with axis 'y' (wing, tail)
        or 'z' (fin: sections stacked upward)."""
        def section(le_x, y, z, chord, axis):
            t = thickness * chord
            # A six-point airfoil: leading edge, upper and lower surfaces, trailing edge.
            pts = [(0.0, 0.0), (0.25, -t * 0.6), (0.7, -t * 0.35), (1.0, 0.0), (0.7, t * 0.25), (0.25, t * 0.4)]
            out = []
            for s, d in pts:
                x = le_x - s * chord
                out.append((x, y, z + d) if axis == "y" else (x, y + d, z))
            return out
        self.loft([section(*root), section(*tip)], colour)

    def write(self, path, header):
        with open(path, "w") as fh:
            for line in header:
                fh.write("# " + line + "\n")
            fh.write("o " + os.path.splitext(os.path.basename(path))[0] + "\n")
            for x, y, z, r, g, b in self.v:
                fh.write(f"v {x:.3f} {y:.3f} {z:.3f} {r:.3f} {g:.3f} {b:.3f}\n")
            for face in self.f:
                fh.write("f " + " ".join(str(i) for i in face) + "\n")

    def triangles(self):
        return sum(len(f) - 2 for f in self.f)


def ellipse_ring(x, cz, ry, rz, n=12):
    # z down: -rz is the top. Ring points go around the x axis.
    return [(x, ry * math.sin(2 * math.pi * k / n), cz - rz * math.cos(2 * math.pi * k / n)) for k in range(n)]


CREAM = (0.93, 0.91, 0.84)
RED = (0.72, 0.10, 0.10)
GLASS = (0.20, 0.28, 0.38)
DARK = (0.12, 0.12, 0.12)
GREY = (0.55, 0.56, 0.58)
PROP = (0.15, 0.15, 0.15)


def navion():
    m = Mesh()
    # Fuselage: cowl behind the spinner at x 8.6, cabin, tail cone to x -18.6
    # (length 27.3 ft with the spinner).
    stations = [  # x, centre z, half width, half height
        (8.6, 0.25, 1.05, 1.05), (7.5, 0.15, 1.55, 1.55), (5.0, 0.0, 1.95, 1.85), (1.0, -0.1, 2.05, 2.0),
        (-3.0, -0.1, 1.85, 1.8), (-8.0, -0.3, 1.25, 1.3), (-13.0, -0.5, 0.75, 0.85), (-18.2, -0.6, 0.25, 0.35)]
    m.loft([ellipse_ring(x, cz, ry, rz) for x, cz, ry, rz in stations], CREAM)
    # Red trim stripe along the side: a thin band just outside the skin.
    for side in (-1, 1):
        pts = [(x, side * (ry + 0.02), cz + 0.1) for x, cz, ry, _ in stations[1:7]]
        band = [[(x, y, z - 0.18), (x, y, z + 0.18)] for x, y, z in pts]
        ids = [[m.vert(p, RED) for p in pair] for pair in band]
        for a, b in zip(ids, ids[1:]):
            m.quad(a[0], b[0], b[1], a[1]) if side > 0 else m.quad(a[0], a[1], b[1], b[0])
    # Bubble canopy (the Navion's sliding canopy) over the cabin.
    canopy = [ellipse_ring(x, cz, ry, rz, 10) for x, cz, ry, rz in
              [(4.2, -1.7, 0.6, 0.2), (3.0, -2.0, 1.45, 0.75), (0.0, -2.0, 1.55, 0.95), (-3.0, -1.9, 1.2, 0.6),
               (-4.8, -1.7, 0.4, 0.15)]]
    m.loft(canopy, GLASS)
    # Low wing: root under the cabin (z 1.3), tips 16.7 ft out with 7.5 deg dihedral.
    dihedral = math.radians(7.5)
    tip_z = 1.3 - 16.7 * math.tan(dihedral)
    for side in (-1, 1):
        m.surface((2.6, side * 1.6, 1.35, 7.2, "y"), (1.5, side * 16.7, tip_z, 4.4, "y"), CREAM)
        # Red wing tips.
        m.surface((1.5, side * 16.7, tip_z, 4.4, "y"), (1.2, side * 16.9, tip_z - 0.05, 3.6, "y"), RED)
    # Horizontal tail (span 13 ft) and fin to 8.5 ft above the ground (z -4.3).
    for side in (-1, 1):
        m.surface((-14.0, side * 0.4, -0.5, 4.2, "y"), (-15.4, side * 6.5, -0.55, 2.6, "y"), CREAM)
    m.surface((-12.6, 0.0, -0.9, 5.8, "z"), (-15.6, 0.0, -4.3, 2.8, "z"), RED)
    # Spinner and a two-blade 88 in propeller in the y-z plane at x 9.6.
    spinner = [ellipse_ring(x, 0.25, r, r, 10) for x, r in [(8.6, 0.95), (9.4, 0.7), (10.1, 0.3)]]
    m.loft(spinner, RED, cap_start=False)
    r_prop = 88.0 / 12.0 / 2.0
    for ang in (0.0, math.pi):
        c, s = math.cos(ang + 0.4), math.sin(ang + 0.4)
        tip = (9.55, r_prop * c, 0.25 - r_prop * s)
        # A blade as a thin tapered plate from the hub to the tip.
        hub = [(9.5, 0.3 * c - 0.18 * s, 0.25 - 0.3 * s - 0.18 * c), (9.6, 0.3 * c + 0.18 * s, 0.25 - 0.3 * s + 0.18 * c)]
        tips = [(9.5, tip[1] - 0.1 * s, tip[2] - 0.1 * c), (9.6, tip[1] + 0.1 * s, tip[2] + 0.1 * c)]
        a = [m.vert(p, PROP) for p in hub]
        b = [m.vert(p, PROP) for p in tips]
        m.quad(a[0], a[1], b[1], b[0])
        m.quad(a[0], b[0], b[1], a[1])
    # Tricycle gear (aircraft/navion_gear.toml): wheels touch z 4.2.
    wheel_r = 0.7
    m.strut((6.2, 0.0, 1.0), (6.2, 0.0, 4.2 - wheel_r), 0.12, GREY)
    m.wheel((6.2, 0.0, 4.2 - wheel_r), wheel_r, 0.45, DARK)
    for side in (-1, 1):
        m.strut((-0.3, side * 3.6, 1.25), (-1.1, side * 4.3, 4.2 - wheel_r), 0.14, GREY)
        m.wheel((-1.1, side * 4.3, 4.2 - wheel_r), wheel_r, 0.5, DARK)
    return m


OLIVE = (0.33, 0.38, 0.30)
ROTOR = (0.10, 0.10, 0.10)


def helicopter():
    m = Mesh()
    # Pod and boom: nose at x 11, boom to x -24 (Lynx-like), pod bottom z 2.5.
    pod = [(11.0, 0.8, 0.3, 0.4), (10.0, 0.6, 1.6, 1.9), (7.0, 0.3, 2.6, 2.6), (2.0, 0.0, 2.8, 2.9),
           (-3.0, -0.2, 2.5, 2.6), (-6.0, -0.6, 1.2, 1.4), (-10.0, -1.0, 0.7, 0.7), (-22.0, -1.4, 0.45, 0.45)]
    m.loft([ellipse_ring(x, cz, ry, rz) for x, cz, ry, rz in pod], OLIVE)
    # Windscreen: a glass cap over the front of the pod.
    m.loft([ellipse_ring(x, cz, ry, rz, 10) for x, cz, ry, rz in
            [(10.2, -0.2, 1.0, 0.5), (8.5, -1.2, 2.0, 1.3), (6.0, -1.9, 2.2, 1.2)]], GLASS)
    # Rotor mast and four-blade main rotor (42 ft) at z -4.
    m.strut((0.5, 0.0, -2.5), (0.5, 0.0, -4.0), 0.35, GREY)
    m.wheel((0.5, 0.0, -4.1), 0.7, 0.5, GREY, 8)  # hub: a short drum (axis y, low-poly)
    r = 21.0
    for k in range(4):
        ang = math.radians(45 + 90 * k)
        c, s = math.cos(ang), math.sin(ang)
        # Blade: 1.2 ft chord plate from the hub to the tip, drooping a little.
        pts = [(0.5 + 0.6 * c - 0.6 * s, 0.6 * s + 0.6 * c, -4.15), (0.5 + 0.6 * c + 0.6 * s, 0.6 * s - 0.6 * c, -4.15),
               (0.5 + r * c + 0.6 * s, r * s - 0.6 * c, -3.7), (0.5 + r * c - 0.6 * s, r * s + 0.6 * c, -3.7)]
        ids = [m.vert(p, ROTOR) for p in pts]
        m.quad(*ids)
        m.quad(ids[3], ids[2], ids[1], ids[0])
    # Fin at the boom's end and a four-blade tail rotor (7.3 ft) on its right.
    m.surface((-19.5, 0.0, -1.3, 3.5, "z"), (-23.0, 0.0, -6.0, 2.5, "z"), OLIVE)
    m.surface((-17.5, 0.3, -1.3, 2.0, "y"), (-18.3, 3.2, -1.3, 1.5, "y"), OLIVE)
    for k in range(4):
        ang = math.radians(90 * k + 20)
        c, s = math.cos(ang), math.sin(ang)
        hub = (-22.5, 0.9, -4.5)
        tip = (hub[0] + 3.6 * c, 0.9, hub[2] - 3.6 * s)
        pts = [(hub[0] - 0.25 * s, 0.9, hub[2] - 0.25 * c), (hub[0] + 0.25 * s, 0.9, hub[2] + 0.25 * c),
               (tip[0] + 0.25 * s, 0.9, tip[2] + 0.25 * c), (tip[0] - 0.25 * s, 0.9, tip[2] - 0.25 * c)]
        ids = [m.vert(p, ROTOR) for p in pts]
        m.quad(*ids)
        m.quad(ids[3], ids[2], ids[1], ids[0])
    # Skids: two tubes at z 5 under the pod, on struts.
    for side in (-1, 1):
        m.strut((8.0, side * 3.4, 5.0), (-6.0, side * 3.4, 5.0), 0.2, GREY)  # along x: a thin tube
        for x in (5.0, -3.0):
            m.strut((x, side * 1.8, 2.2), (x, side * 3.4, 5.0), 0.15, GREY)
    return m


def main():
    nav = navion()
    nav.write(os.path.join(OUT, "navion.obj"), [
        "PhEagle low-poly Navion (low wing, one propeller, tricycle gear), generated by",
        "scripts/make_aircraft_models.py. Body axes: x forward, y right, z down; feet;",
        "origin at the c.g. Span 33.4 ft, length 27.3 ft, gear of navion_gear.toml.",
        "Vertex colors: v x y z r g b (linear RGB 0..1)."])
    heli = helicopter()
    heli.write(os.path.join(OUT, "helicopter.obj"), [
        "PhEagle low-poly light helicopter (Lynx-like: pod, boom, 4-blade 42 ft rotor,",
        "tail rotor, skids), generated by scripts/make_aircraft_models.py.",
        "Body axes: x forward, y right, z down; feet; origin at the c.g.",
        "Vertex colors: v x y z r g b (linear RGB 0..1)."])
    print(f"navion.obj: {nav.triangles()} triangles; helicopter.obj: {heli.triangles()} triangles")


if __name__ == "__main__":
    main()
