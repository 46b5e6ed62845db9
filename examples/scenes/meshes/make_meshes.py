#!/usr/bin/env python3
"""Writes the STL files of the shipped mesh scenes (examples/scenes/*-stl*.json),
in millimetres, as a CAD program exports them: each file one closed solid,
triangles wound counter-clockwise seen from outside.

  python3 examples/scenes/meshes/make_meshes.py [output directory]

Parts have their origin at their centroid (the part frame is at the centre of
mass). Fixtures are a 120 x 120 mm block, top face at z = 0, with a blind
opening 25 mm deep above a 10 mm floor, as the box Peg scenes have:
  round-peg.stl            10 mm round peg (a 32-gon), 50 mm long   (binary)
  round-hole-block.stl     a 10.5 mm round hole                     (binary)
  square-peg.stl           10 x 10 x 50 mm square peg               (ASCII)
  chamfered-hole-block.stl a 10.5 mm square hole, 1.5 mm x 45 deg chamfer (binary)
  l-part.stl               an L-shaped part, 20 x 20 mm, arms 10 mm, 30 mm long (binary)
  l-pocket-block.stl       the L, 0.25 mm larger all round, as a pocket (binary)
"""

import math
import os
import struct
import sys

SEGMENTS = 32  # a multiple of 8, so that rays from the centre hit a square's corners


def ring_circle(radius, n=SEGMENTS):
    return [(radius * math.cos(2 * math.pi * i / n), radius * math.sin(2 * math.pi * i / n)) for i in range(n)]


def ring_square(half):
    return [(-half, -half), (half, -half), (half, half), (-half, half)]


def l_outline(offset=0.0):
    """The L (arm width 10 mm, 20 x 20 mm overall), counter-clockwise, grown by `offset`."""
    o = offset
    return [(-10 - o, -10 - o), (10 + o, -10 - o), (10 + o, 0 + o), (0 + o, 0 + o), (0 + o, 10 + o), (-10 - o, 10 + o)]


L_CENTROID = (-5.0 / 3.0, -5.0 / 3.0)  # of the L's area: 200 mm^2 at (0, -5), 100 mm^2 at (-5, 5)


def shifted(ring, dx, dy):
    return [(x + dx, y + dy) for (x, y) in ring]


def prism(outline, z0, z1, centre=(0.0, 0.0)):
    """A closed prism of a counter-clockwise outline that is star-shaped from `centre`."""
    triangles = []
    n = len(outline)
    bottom = [(x, y, z0) for (x, y) in outline]
    top = [(x, y, z1) for (x, y) in outline]
    for i in range(n):
        j = (i + 1) % n
        triangles += [(bottom[i], bottom[j], top[j]), (bottom[i], top[j], top[i])]
        triangles.append(((centre[0], centre[1], z1), top[i], top[j]))
        triangles.append(((centre[0], centre[1], z0), bottom[j], bottom[i]))
    return triangles


def ray_to_square(centre, point, half):
    """Where the ray from `centre` through `point` leaves the square |x|, |y| <= half."""
    dx, dy = point[0] - centre[0], point[1] - centre[1]
    t = min((half - centre[0]) / dx if dx > 0 else (-half - centre[0]) / dx if dx < 0 else math.inf,
            (half - centre[1]) / dy if dy > 0 else (-half - centre[1]) / dy if dy < 0 else math.inf)
    return (centre[0] + t * dx, centre[1] + t * dy)


def angle_from(centre, point):
    return math.atan2(point[1] - centre[1], point[0] - centre[0]) % (2 * math.pi)


def block_with_opening(rings, half=60.0, floor_z=-35.0, centre=(0.0, 0.0)):
    """A block |x|, |y| <= half, from floor_z to z = 0, with a blind opening.

    `rings` are (z, outline) from the top face (z = 0) down to the opening's
    bottom, each outline counter-clockwise, with the same vertex count, and
    star-shaped from `centre`. The top face is cut into convex pieces along
    rays from `centre` through each vertex of the top ring."""
    triangles = []
    top_z, top_ring = rings[0]
    n = len(top_ring)
    corners = [(half, half), (-half, half), (-half, -half), (half, -half)]
    outer = []  # (angle, point, index of the top-ring vertex the ray passes through or None)
    for i, p in enumerate(top_ring):
        outer.append((angle_from(centre, p), ray_to_square(centre, p, half), i))
    for c in corners:
        a = angle_from(centre, c)
        if all(abs(a - o[0]) > 1e-9 for o in outer):
            outer.append((a, c, None))
    outer.sort(key=lambda o: o[0])
    start = next(k for k, o in enumerate(outer) if o[2] == 0)
    outer = outer[start:] + outer[:start]
    # Top face: for each pair of consecutive top-ring vertices, the convex region
    # between their rays, the ring edge and the block's edge.
    ray_of = [k for k, o in enumerate(outer) if o[2] is not None]
    for i in range(n):
        j = (i + 1) % n
        k0, k1 = ray_of[i], ray_of[j] if j != 0 else len(outer)
        polygon = [(*top_ring[i], top_z), (*top_ring[j], top_z)]
        polygon += [(*outer[k % len(outer)][1], top_z) for k in range(k1, k0 - 1, -1)]
        polygon.reverse()  # counter-clockwise seen from above: the top face faces up
        for t in range(1, len(polygon) - 1):
            triangles.append((polygon[0], polygon[t], polygon[t + 1]))
    # The opening's walls, ring to ring (their outward normals point into the opening).
    for (za, ra), (zb, rb) in zip(rings, rings[1:]):
        for i in range(n):
            j = (i + 1) % n
            triangles += [((*ra[i], za), (*rb[j], zb), (*rb[i], zb)), ((*ra[i], za), (*ra[j], za), (*rb[j], zb))]
    bottom_z, bottom_ring = rings[-1]
    for i in range(n):
        j = (i + 1) % n
        triangles.append(((centre[0], centre[1], bottom_z), (*bottom_ring[i], bottom_z), (*bottom_ring[j], bottom_z)))
    # The block's sides and underside, through the same boundary points as the top face.
    boundary = [o[1] for o in outer]
    m = len(boundary)
    for k in range(m):
        a, b = boundary[k], boundary[(k + 1) % m]
        triangles += [((*a, floor_z), (*b, floor_z), (*b, top_z)), ((*a, floor_z), (*b, top_z), (*a, top_z))]
        triangles.append(((0.0, 0.0, floor_z), (*b, floor_z), (*a, floor_z)))
    return triangles


def normal(t):
    (ax, ay, az), (bx, by, bz), (cx, cy, cz) = t
    ux, uy, uz, vx, vy, vz = bx - ax, by - ay, bz - az, cx - ax, cy - ay, cz - az
    nx, ny, nz = uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx
    length = math.sqrt(nx * nx + ny * ny + nz * nz) or 1.0
    return (nx / length, ny / length, nz / length)


def write_binary(path, name, triangles):
    with open(path, "wb") as f:
        f.write(("aobest " + name).encode().ljust(80, b" "))
        f.write(struct.pack("<I", len(triangles)))
        for t in triangles:
            f.write(struct.pack("<3f", *normal(t)))
            for v in t:
                f.write(struct.pack("<3f", *v))
            f.write(struct.pack("<H", 0))


def write_ascii(path, name, triangles):
    with open(path, "w") as f:
        f.write("solid %s\n" % name)
        for t in triangles:
            f.write("  facet normal %.6g %.6g %.6g\n    outer loop\n" % normal(t))
            for v in t:
                f.write("      vertex %.6f %.6f %.6f\n" % v)
            f.write("    endloop\n  endfacet\n")
        f.write("endsolid %s\n" % name)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    chamfer = 1.5
    l_part = shifted(l_outline(), -L_CENTROID[0], -L_CENTROID[1])
    l_pocket = shifted(l_outline(0.25), -L_CENTROID[0], -L_CENTROID[1])
    kernel = (-5.0 - L_CENTROID[0] + 0.3, -5.0 - L_CENTROID[1] + 0.7)  # inside the L's corner square
    write_binary(os.path.join(out, "round-peg.stl"), "round-peg", prism(ring_circle(5.0), -25.0, 25.0))
    write_binary(os.path.join(out, "round-hole-block.stl"), "round-hole-block",
                 block_with_opening([(0.0, ring_circle(5.25)), (-25.0, ring_circle(5.25))]))
    write_ascii(os.path.join(out, "square-peg.stl"), "square-peg", prism(ring_square(5.0), -25.0, 25.0))
    write_binary(os.path.join(out, "chamfered-hole-block.stl"), "chamfered-hole-block",
                 block_with_opening([(0.0, ring_square(5.25 + chamfer)), (-chamfer, ring_square(5.25)),
                                     (-25.0, ring_square(5.25))]))
    write_binary(os.path.join(out, "l-part.stl"), "l-part", prism(l_part, -15.0, 15.0, kernel))
    write_binary(os.path.join(out, "l-pocket-block.stl"), "l-pocket-block",
                 block_with_opening([(0.0, l_pocket), (-20.0, l_pocket)], centre=kernel))


if __name__ == "__main__":
    main()
