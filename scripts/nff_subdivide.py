#!/usr/bin/env python3
"""Split every triangle (`p 3`) of an NFF scene into 4 at its edge midpoints, LEVEL times.

usage: nff_subdivide.py in.nff out.nff LEVEL

The surface does not change (the triangles are flat and a shared edge gets the same midpoint
from both sides), so the image and the ray tree stay those of the input while the triangle
count grows 4^LEVEL times: what scripts/speed-table.sh --scaling renders to see how Luz's cost
grows with the number of primitives alone. Everything that is not a `p 3` (the camera, lights,
materials, spheres, larger polygons, patches) is copied as it is. Only the standard library.
"""
import sys


def split(tri, level):
    if level == 0:
        return [tri]
    a, b, c = tri
    ab = tuple((x + y) / 2 for x, y in zip(a, b))
    bc = tuple((x + y) / 2 for x, y in zip(b, c))
    ca = tuple((x + y) / 2 for x, y in zip(c, a))
    out = []
    for t in ((a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)):
        out.extend(split(t, level - 1))
    return out


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__.strip().splitlines()[2])
    src, dst, level = sys.argv[1], sys.argv[2], int(sys.argv[3])
    if level < 0:
        sys.exit("nff_subdivide.py: LEVEL must be >= 0")
    lines = open(src).read().splitlines()
    count = 0
    with open(dst, "w") as out:
        i = 0
        while i < len(lines):
            words = lines[i].split()
            if words == ["p", "3"] and i + 3 < len(lines):
                try:
                    tri = tuple(tuple(float(x) for x in lines[i + k].split()[:3]) for k in (1, 2, 3))
                except ValueError:
                    sys.exit(f"{src}:{i + 2}: p 3: expected three vertex lines of three numbers")
                for t in split(tri, level):
                    out.write("p 3\n")
                    for v in t:
                        out.write(f"{v[0]:.9g} {v[1]:.9g} {v[2]:.9g}\n")
                    count += 1
                i += 4
            else:
                out.write(lines[i] + "\n")
                i += 1
    print(f"{dst}: {count} triangles")


if __name__ == "__main__":
    main()
