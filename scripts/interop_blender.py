# Run by scripts/interop.sh inside headless Blender:
#   blender -b --factory-startup --python scripts/interop_blender.py -- CASE...
# where each CASE is LABEL=IMPORTER:FILE[:EXPECT], IMPORTER one of obj (bpy.ops.wm.obj_import,
# Blender 3.4's File > Import > Wavefront), obj-legacy (the Python importer, "(legacy)"), gltf
# or ply, and EXPECT "pass" (default) or "miswired" (a negative control: the check must find
# the normal map wiring wrong). Imports each file into an empty scene, compares what Blender
# built with texgen's files (the file's own counts and the set manifest beside it) and prints
# one "interop: LABEL: PASS|FAIL ..." line per case, then exits 1 if any case went wrong.
import json
import os
import struct
import sys

import numpy

numpy.bool = bool  # Debian's Blender 3.4 glTF importer still uses the alias numpy 1.24 dropped

import bpy  # noqa: E402


def obj_counts(path):
    """Vertex, face and distinct-uv counts of texgen's OBJ (uvs as Blender stores them: float)."""
    vertices = faces = 0
    uvs = set()
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                vertices += 1
            elif line.startswith("vt "):
                u, v = line.split()[1:3]
                uvs.add(tuple(numpy.float32([float(u), float(v)])))
            elif line.startswith("f "):
                faces += 1
    return vertices, faces, len(uvs)


def gltf_counts(path):
    """Vertex, triangle and distinct-uv counts of texgen's glTF (its one primitive)."""
    with open(path) as f:
        gltf = json.load(f)
    primitive = gltf["meshes"][0]["primitives"][0]
    accessors = gltf["accessors"]
    vertices = accessors[primitive["attributes"]["POSITION"]]["count"]
    faces = accessors[primitive["indices"]]["count"] // 3
    uv_accessor = accessors[primitive["attributes"]["TEXCOORD_0"]]
    view = gltf["bufferViews"][uv_accessor["bufferView"]]
    with open(os.path.join(os.path.dirname(path), gltf["buffers"][view["buffer"]]["uri"]), "rb") as f:
        data = f.read()
    offset = view.get("byteOffset", 0) + uv_accessor.get("byteOffset", 0)
    uv = numpy.frombuffer(data, numpy.float32, 2 * uv_accessor["count"], offset).reshape(-1, 2)
    uv = uv.copy()
    uv[:, 1] = numpy.float32(1) - uv[:, 1]  # glTF's top-left origin, flipped as Blender does
    return vertices, faces, len({tuple(p) for p in uv})


def ply_contents(path):
    """Vertex and face counts of texgen's binary PLY and each vertex's colour bytes."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().splitlines()
    counts = {l.split()[1]: int(l.split()[2]) for l in header if l.startswith("element ")}
    vertex_properties = []
    in_vertex = False
    for line in header:
        if line.startswith("element "):
            in_vertex = line.split()[1] == "vertex"
        elif line.startswith("property ") and in_vertex:
            vertex_properties.append(line.split())
    names = [p[2] for p in vertex_properties]
    colours = None
    if {"red", "green", "blue"} <= set(names):
        fmt = "<" + "".join("f" if p[1] == "float" else "B" for p in vertex_properties)
        size = struct.calcsize(fmt)
        index = [names.index(c) for c in ("red", "green", "blue")]
        colours = []
        for i in range(counts["vertex"]):
            record = struct.unpack_from(fmt, data, end + i * size)
            colours.append(tuple(record[k] for k in index))
    return counts["vertex"], counts["face"], colours


def image_name(node):
    return os.path.basename(bpy.path.abspath(node.image.filepath)) if node.image else None


def linked_from(socket):
    return socket.links[0].from_node if socket.is_linked else None


def check_image(node, fed, want, problems):
    """True when `node`, which feeds `fed`, is an image node showing file `want`, loaded."""
    if node is None or node.bl_idname != "ShaderNodeTexImage":
        problems.append(f"{fed} is not fed by an image")
    elif image_name(node) != want:
        problems.append(f"{fed} reads {image_name(node)} (want {want})")
    elif tuple(node.image.size) == (0, 0):
        problems.append(f"{want} did not load")
    else:
        return True
    return False


def check_material(obj, files, problems, notes):
    """Base colour image -> Principled Base Color; normal image -> Normal Map -> Normal."""
    materials = [m for m in obj.data.materials if m and m.use_nodes]
    if len(materials) != 1:
        problems.append(f"{len(materials)} node materials (want 1)")
        return
    nodes = materials[0].node_tree.nodes
    bsdfs = [n for n in nodes if n.bl_idname == "ShaderNodeBsdfPrincipled"]
    if len(bsdfs) != 1:
        problems.append(f"{len(bsdfs)} Principled BSDFs (want 1)")
        return
    bsdf = bsdfs[0]
    base = linked_from(bsdf.inputs["Base Color"])
    if check_image(base, "Base Color", files["basecolor"], problems):
        space = base.image.colorspace_settings.name
        if space != "sRGB":
            problems.append(f"{files['basecolor']} loaded as {space}, not sRGB")
    normal_map = linked_from(bsdf.inputs["Normal"])
    if normal_map is None or normal_map.bl_idname != "ShaderNodeNormalMap":
        problems.append("Normal is not fed by a Normal Map node")
        return
    image = linked_from(normal_map.inputs["Color"])
    if check_image(image, "the Normal Map node", files["normal"], problems):
        space = image.image.colorspace_settings.name
        if space != "Non-Color":
            notes.append(f"{files['normal']} loaded as {space}, not Non-Color: set its Color "
                         "Space to Non-Color by hand")
    strength = normal_map.inputs["Strength"].default_value
    if abs(strength - 1.0) > 1e-6:
        problems.append(f"Normal Map strength {strength:g} (want 1)")


def check_counts(obj, vertices, faces, uvs, problems):
    mesh = obj.data
    if len(mesh.vertices) != vertices or len(mesh.polygons) != faces:
        problems.append(f"{len(mesh.vertices)} vertices / {len(mesh.polygons)} faces in Blender, "
                        f"{vertices} / {faces} in the file")
    if len(mesh.loops) != 3 * faces:
        problems.append(f"{len(mesh.loops)} corners (want {3 * faces})")
    if uvs is None:
        return
    if len(mesh.uv_layers) != 1:
        problems.append(f"{len(mesh.uv_layers)} uv layers (want 1)")
        return
    layer = mesh.uv_layers[0].data
    flat = numpy.empty(2 * len(layer), numpy.float32)
    layer.foreach_get("uv", flat)
    distinct = len({tuple(p) for p in flat.reshape(-1, 2)})
    if distinct != uvs:
        problems.append(f"{distinct} distinct uvs in Blender, {uvs} in the file")


def check_ply_colours(obj, colours, problems):
    mesh = obj.data
    if colours is None:
        problems.append("the PLY has no red/green/blue")
        return
    if len(mesh.color_attributes) != 1:
        problems.append(f"{len(mesh.color_attributes)} colour attributes (want 1)")
        return
    attribute = mesh.color_attributes[0]
    if attribute.domain == "CORNER":
        index = numpy.empty(len(mesh.loops), numpy.int32)
        mesh.loops.foreach_get("vertex_index", index)
    else:
        index = numpy.arange(len(mesh.vertices))
    srgb = numpy.empty(4 * len(attribute.data), numpy.float32)
    attribute.data.foreach_get("color_srgb", srgb)
    srgb = srgb.reshape(-1, 4)[:, :3]
    expected = numpy.asarray(colours, numpy.float32)[index] / 255.0
    worst = float(numpy.abs(srgb - expected).max())
    if worst > 0.5 / 255.0:
        problems.append(f"vertex colours differ from the file's by up to {worst * 255:.1f}/255")
    if float(expected.std()) == 0.0:
        problems.append("every vertex has the same colour")


def run_case(case):
    label, rest = case.split("=", 1)
    importer, path, *expect = rest.split(":")
    expect = expect[0] if expect else "pass"
    bpy.ops.wm.read_factory_settings(use_empty=True)
    folder = os.path.dirname(path)
    stem = os.path.splitext(os.path.basename(path))[0]
    with open(os.path.join(folder, stem + ".json")) as f:
        files = json.load(f)["files"]
    problems, notes = [], []
    if importer == "obj":
        bpy.ops.wm.obj_import(filepath=path)
    elif importer == "obj-legacy":
        bpy.ops.import_scene.obj(filepath=path)
    elif importer == "gltf":
        bpy.ops.import_scene.gltf(filepath=path)
    elif importer == "ply":
        bpy.ops.import_mesh.ply(filepath=path)
    else:
        raise SystemExit(f"interop: unknown importer {importer}")
    objects = [o for o in bpy.data.objects if o.type == "MESH"]
    if len(objects) != 1:
        return label, expect, [f"{len(objects)} mesh objects imported (want 1)"], notes, ""
    obj = objects[0]
    if importer == "ply":
        vertices, faces, colours = ply_contents(path)
        check_counts(obj, vertices, faces, None, problems)
        check_ply_colours(obj, colours, problems)
        if len(obj.data.uv_layers) == 0:
            notes.append("uvs not imported (Blender's PLY importer reads only per-vertex s,t; "
                         "texgen writes per-corner texcoord lists to keep seams)")
        summary = f"{vertices} vertices, {faces} faces, vertex colours equal to the file's"
    else:
        vertices, faces, uvs = (obj_counts if importer.startswith("obj") else gltf_counts)(path)
        check_counts(obj, vertices, faces, uvs, problems)
        check_material(obj, files, problems, notes)
        summary = (f"{vertices} vertices, {faces} faces, {uvs} uvs, {files['basecolor']} -> "
                   f"Base Color, {files['normal']} -> Normal Map -> Normal")
    return label, expect, problems, notes, summary


def main():
    cases = sys.argv[sys.argv.index("--") + 1:]
    failed = 0
    for case in cases:
        label, expect, problems, notes, summary = run_case(case)
        if expect == "miswired":
            ok = any("Normal Map node reads" in p for p in problems)
            verdict = "PASS" if ok else "FAIL"
            detail = ("miswired as expected: " + "; ".join(problems) if ok
                      else "expected the normal map wiring to be wrong, but it was not")
        else:
            ok = not problems
            verdict = "PASS" if ok else "FAIL"
            detail = summary if ok else "; ".join(problems)
        if notes:
            detail += " (note: " + "; ".join(notes) + ")"
        print(f"interop: {label}: {verdict} {detail}", flush=True)
        failed += not ok
    sys.exit(1 if failed else 0)


main()
