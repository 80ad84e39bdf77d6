#!/usr/bin/env python3
"""Writes the fuzzing seed corpora (tests/fuzz/corpus/<harness>/): small real files and their
truncations. Rerun after changing it; the output is committed (a few KB per harness)."""

import base64
import json
import pathlib
import shutil
import struct
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[2]
OUT = ROOT / "tests" / "fuzz" / "corpus"
DATA = ROOT / "tests" / "surfaces" / "data"


def put(harness, name, data, truncate=True):
    folder = OUT / harness
    folder.mkdir(parents=True, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    (folder / name).write_bytes(data)
    if truncate and len(data) > 8:
        (folder / ("trunc_half_" + name)).write_bytes(data[: len(data) // 2])
        (folder / ("trunc_last_" + name)).write_bytes(data[:-1])


def copy_test_data(harness, suffix):
    for path in sorted(DATA.glob("*" + suffix)) + sorted((DATA / "broken").glob("*" + suffix)):
        put(harness, path.name, path.read_bytes(), truncate=path.parent == DATA)


# A unit square of two triangles with uvs, the content of the binary seeds.
SQUARE = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
UVS = [(0, 0), (1, 0), (1, 1), (0, 1)]
TRIANGLES = [(0, 1, 2), (0, 2, 3)]


def binary_ply(endian):
    fmt = "<" if endian == "little" else ">"
    header = (
        "ply\nformat binary_%s_endian 1.0\nelement vertex 4\nproperty float x\n"
        "property float y\nproperty float z\nproperty float u\nproperty float v\n"
        "element face 2\nproperty list uchar int vertex_indices\nend_header\n" % endian
    ).encode()
    body = b"".join(struct.pack(fmt + "5f", *p, *t) for p, t in zip(SQUARE, UVS))
    body += b"".join(struct.pack(fmt + "B3i", 3, *t) for t in TRIANGLES)
    return header + body


def binary_stl():
    out = bytearray(b"texgen fuzz seed".ljust(80, b" ")) + struct.pack("<I", len(TRIANGLES))
    for t in TRIANGLES:
        out += struct.pack("<3f", 0, 0, 1)
        for i in t:
            out += struct.pack("<3f", *SQUARE[i])
        out += b"\0\0"
    return bytes(out)


def gltf_model(buffer_uri):
    return {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "translation": [0, 0, 1], "children": [1]}, {"mesh": 0, "scale": [1, 1, -1]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2}]}],
        "buffers": [{"byteLength": 92, **({"uri": buffer_uri} if buffer_uri else {})}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 48},
            {"buffer": 0, "byteOffset": 48, "byteLength": 32},
            {"buffer": 0, "byteOffset": 80, "byteLength": 12},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"},
            {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"},
        ],
    }


def gltf_buffer():
    data = b"".join(struct.pack("<3f", *p) for p in SQUARE)
    data += b"".join(struct.pack("<2f", *t) for t in UVS)
    data += struct.pack("<6H", *[i for t in TRIANGLES for i in t])
    return data


def glb():
    text = json.dumps(gltf_model(None), separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    binary = gltf_buffer()
    binary += b"\0" * (-len(binary) % 4)
    chunks = struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(binary), b"BIN\0") + binary
    return struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks


def manifest(**changes):
    m = {
        "generator": "solid:marble", "version": "0.1.0", "name": "set",
        "files": {"basecolor": "set_basecolor.png", "height": "set_height.png",
                  "normal": "set_normal.png", "displacement": "set_displacement.exr"},
        "color_spaces": {"basecolor": "sRGB", "height": "linear", "normal": "linear",
                         "displacement": "linear"},
        "height_encoding": {"mid_level": 0.5, "scale": 0.02, "amplitude": 0.01,
                            "unit": "object units"},
        "tileable": True, "size": [4, 4],
    }
    m.update(changes)
    return json.dumps(m, indent=1)


def main():
    # The inputs of fuzzer findings (finding_*, added by hand with their fix) stay.
    findings = {path.relative_to(OUT): path.read_bytes() for path in OUT.glob("*/finding_*")}
    shutil.rmtree(OUT, ignore_errors=True)
    for name, data in findings.items():
        put(name.parent.name, name.name, data, truncate=False)
    copy_test_data("mesh_obj_fuzz", ".obj")
    copy_test_data("mesh_off_fuzz", ".off")
    copy_test_data("mesh_ply_fuzz", ".ply")
    put("mesh_ply_fuzz", "square_le.ply", binary_ply("little"))
    put("mesh_ply_fuzz", "square_be.ply", binary_ply("big"))
    copy_test_data("mesh_stl_fuzz", ".stl")
    put("mesh_stl_fuzz", "square_binary.stl", binary_stl())
    copy_test_data("mesh_gltf_fuzz", ".gltf")
    uri = "data:application/octet-stream;base64," + base64.b64encode(gltf_buffer()).decode()
    put("mesh_gltf_fuzz", "square_embedded.gltf", json.dumps(gltf_model(uri), indent=1))
    put("mesh_gltf_fuzz", "square_external.gltf", json.dumps(gltf_model("square.bin")), truncate=False)
    copy_test_data("mesh_glb_fuzz", ".glb")
    put("mesh_glb_fuzz", "square.glb", glb())

    docs = (ROOT / "docs" / "preview.md").read_text()
    rig = docs.split("```json\n", 1)[1].split("```", 1)[0]
    put("light_fuzz", "doc_example.json", rig)
    put("light_fuzz", "ambient_only.json", '{"global_ambient": 0.1, "lights": []}', truncate=False)

    for folder in (ROOT / "procedural" / "presets", ROOT / "surfaces" / "presets" / "reaction-diffusion"):
        for path in sorted(folder.glob("*.json")):
            put("preset_fuzz", path.name, path.read_bytes(), truncate=path.name.startswith(("marble-white", "spots-turk")))

    marble_ramp = '[{"t":0,"color":"#3a3a3e"},{"t":1,"color":[1,0.9,0.8]}]'
    put("set_fuzz", "marble", "marble\n7\noctaves=6\nturbulence=2.5\ndirection=[1,0.5,0.25]\ncolor_ramp=%s\n" % marble_ramp, truncate=False)
    put("set_fuzz", "wood", "wood\n\nfrequency=3\n", truncate=False)
    put("set_fuzz", "spots", "spots\n3\nanisotropy=8\ndirection=z\nscheme=imex\nbeta=12.5\n", truncate=False)
    put("set_fuzz", "gray_scott", "gray-scott\n18446744073709551615\ndt=0.5\nshow=b\ninvert=true\n", truncate=False)
    put("set_fuzz", "synth", "synth\n1\nneighbourhood=7\nlevels=3\nrelief=2\njitter=0.5\njitter_block=4\noccurrence_weight=1\niterations=2\n", truncate=False)

    put("manifest_fuzz", "set.json", manifest())
    put("manifest_fuzz", "linear.json", manifest(color_spaces={"basecolor": "linear"}, height_encoding={}), truncate=False)
    put("manifest_fuzz", "no_displacement.json", manifest(files={"basecolor": "set_basecolor.png", "height": "set_height.png", "normal": "set_normal.png"}), truncate=False)

    # Small images in the formats exemplars come in, written by oiiotool (openimageio-tools).
    scratch = OUT / "scratch"
    scratch.mkdir()
    images = {
        "image_png_fuzz": [("rgb8.png", "3", "uint8"), ("grey16.png", "1", "uint16"), ("rgba8.png", "4", "uint8")],
        "image_exr_fuzz": [("rgb_half.exr", "3", "half"), ("grey_float.exr", "1", "float")],
    }
    for harness, files in images.items():
        for name, channels, pixel in files:
            subprocess.run(["oiiotool", "--pattern", "checker:width=2:height=2", "6x5", channels,
                            "-d", pixel, "-o", str(scratch / name)], check=True)
            put(harness, name, (scratch / name).read_bytes())
            # Environment maps are read from the same formats (one channel is refused there).
            put(harness.replace("image_", "environment_"), name, (scratch / name).read_bytes())
    shutil.rmtree(scratch)


if __name__ == "__main__":
    main()
