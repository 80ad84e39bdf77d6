#!/usr/bin/env python3
"""Superlinearity check of the readers: generates large adversarial inputs at 1/4, 1/2 and
1 MiB, runs the fuzz harness binary on each (one execution, sanitizers on) and prints the
time per size. Linear reading doubles the time with the size (ratios near 2). The time is
CPU time (user + system), less sensitive than wall time to a shared machine: one process
executes the input SCALING_REPEATS times (default 5), less the same for an empty input, per
execution; the median of three such measurements.
Usage: tests/fuzz/scaling.py [BUILD_DIR]  (default build/fuzz, built by scripts/fuzz.sh)."""

import math
import os
import pathlib
import resource
import statistics
import struct
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
REPEATS = int(os.environ.get("SCALING_REPEATS", "5"))  # the median of
BIN = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ROOT / "build" / "fuzz") / "tests" / "fuzz"


def grid_obj(size):  # many short lines: a triangulated grid (about `size` bytes, whole)
    n = max(2, int(math.sqrt(size / 45)))
    lines = ["v %d %d 0" % (i, j) for j in range(n) for i in range(n)]
    for j in range(n - 1):
        for i in range(n - 1):
            a = j * n + i + 1
            lines.append("f %d %d %d" % (a, a + 1, a + n + 1))
            lines.append("f %d %d %d" % (a, a + n + 1, a + n))
    return ("\n".join(lines) + "\n").encode()


def polygon_obj(size):  # one convex polygon with every vertex: the triangulation's worst case
    n = size // 40
    lines = ["v %.6f %.6f 0" % (math.cos(2 * math.pi * k / n), math.sin(2 * math.pi * k / n)) for k in range(n)]
    return ("\n".join(lines) + "\nf " + " ".join(str(k + 1) for k in range(n)) + "\n").encode()


def comb_obj(size):  # one concave polygon: a comb of thin teeth on one long side
    teeth = size // 48
    lines = ["v 0 0 0", "v %d 0 0" % teeth]
    lines += ["v %g %d 0" % (i / 2, 10 if i % 2 else 1) for i in range(2 * teeth, -1, -1)]
    return ("\n".join(lines) + "\nf " + " ".join(str(k + 1) for k in range(len(lines))) + "\n").encode()


def continued_obj(size):  # one record continued over many lines
    return ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 \\\n" + "2 \\\n" * (size // 4) + "3\n").encode()


def grid_off(size):
    n = max(2, int(math.sqrt(size / 40)))
    verts = ["%d %d 0" % (i, j) for j in range(n) for i in range(n)]
    faces = ["3 %d %d %d" % (j * n + i, j * n + i + 1, (j + 1) * n + i + 1) for j in range(n - 1) for i in range(n - 1)]
    return ("OFF\n%d %d 0\n" % (len(verts), len(faces)) + "\n".join(verts + faces) + "\n").encode()


def binary_ply(size):
    n = max(2, int(math.sqrt(size / 40)))
    header = ("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
              "property float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n"
              % (n * n, (n - 1) ** 2)).encode()
    body = b"".join(struct.pack("<3f", i, j, 0) for j in range(n) for i in range(n))
    body += b"".join(struct.pack("<B3i", 3, j * n + i, j * n + i + 1, (j + 1) * n + i + 1)
                     for j in range(n - 1) for i in range(n - 1))
    return header + body


def ascii_stl(size):
    facet = "facet normal 0 0 1\nouter loop\nvertex %d 0 0\nvertex %d 1 0\nvertex %d 0 1\nendloop\nendfacet\n"
    return ("solid s\n" + "".join(facet % (k, k, k) for k in range(size // 90)) + "endsolid s\n").encode()


def nested_gltf(size):  # deeply nested JSON in "extras"
    depth = size // 2
    return ('{"asset":{"version":"2.0"},"extras":' + "[" * depth + "]" * depth + "}").encode()


def nested_lights(size):
    depth = size // 2
    return ('{"lights":' + "[" * depth + "]" * depth + "}").encode()


def many_lights(size):
    light = '{"type":"point","position":[1,2,3],"diffuse":[1,1,1]},'
    return ('{"lights":[' + light * (size // len(light)) + '{"type":"ambient"}]}').encode()


def long_preset(size):
    return ('{"pattern":"marble","parameters":{"octaves":6' + ',"x":1' * (size // 6) + "}}").encode()


CASES = [
    ("mesh_obj_fuzz", "grid", grid_obj),
    ("mesh_obj_fuzz", "one polygon", polygon_obj),
    ("mesh_obj_fuzz", "concave comb", comb_obj),
    ("mesh_obj_fuzz", "continued record", continued_obj),
    ("mesh_off_fuzz", "grid", grid_off),
    ("mesh_ply_fuzz", "binary grid", binary_ply),
    ("mesh_stl_fuzz", "ASCII facets", ascii_stl),
    ("mesh_gltf_fuzz", "nested JSON", nested_gltf),
    ("light_fuzz", "nested JSON", nested_lights),
    ("light_fuzz", "many lights", many_lights),
    ("preset_fuzz", "many keys", long_preset),
]


def cpu_seconds(harness, path):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    result = subprocess.run([str(BIN / harness)] + [str(path)] * REPEATS, capture_output=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if result.returncode != 0:
        sys.exit("%s failed on %s:\n%s" % (harness, path, result.stderr.decode()[-2000:]))
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def run(harness, path, empty):
    return statistics.median(
        (cpu_seconds(harness, path) - cpu_seconds(harness, empty)) / REPEATS for _ in range(3))


def main():
    sizes = [1 << 18, 1 << 19, 1 << 20]
    with tempfile.TemporaryDirectory() as scratch:
        empty = pathlib.Path(scratch) / "empty"
        empty.write_bytes(b"")
        print("%-16s %-18s %s" % ("harness", "input", "  ".join("%5d KiB" % (s >> 10) for s in sizes) + "  ratios"))
        for harness, label, make in CASES:
            if not (BIN / harness).exists():
                print("%-16s %-18s not built" % (harness, label))
                continue
            times = []
            for size in sizes:
                path = pathlib.Path(scratch) / ("%s_%d" % (harness, size))
                path.write_bytes(make(size))
                times.append(max(run(harness, path, empty), 1e-3))
            ratios = [b / a for a, b in zip(times, times[1:])]
            print("%-16s %-18s %s  %s" % (harness, label, "  ".join("%7.3f s" % t for t in times),
                                        " ".join("%.2f" % r for r in ratios)), flush=True)


if __name__ == "__main__":
    main()
