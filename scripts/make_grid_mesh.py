#!/usr/bin/env python3
"""Writes an N x N quad grid over the unit square (z = 0) with uvs = (x, y) as OBJ: 2 N^2
triangles once texgen splits the quads. Used to measure memory at large inputs and at
`texgen mesh --displace`'s triangle cap (docs/reliability.md):

    scripts/make_grid_mesh.py 1000 grid.obj    # 2,000,000 triangles, ~100 MB
"""
import sys


def main() -> int:
    if len(sys.argv) != 3 or not sys.argv[1].isdigit() or int(sys.argv[1]) < 1:
        print("usage: make_grid_mesh.py N OUT.obj  (N >= 1 quads per side)", file=sys.stderr)
        return 2
    n = int(sys.argv[1])
    with open(sys.argv[2], "w") as f:
        w = f.write
        for j in range(n + 1):
            for i in range(n + 1):
                w(f"v {i / n:.6f} {j / n:.6f} 0\n")
        for j in range(n + 1):
            for i in range(n + 1):
                w(f"vt {i / n:.6f} {j / n:.6f}\n")
        for j in range(n):
            for i in range(n):
                a = j * (n + 1) + i + 1
                b, c = a + 1, a + n + 1
                w(f"f {a}/{a} {b}/{b} {c + 1}/{c + 1} {c}/{c}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
