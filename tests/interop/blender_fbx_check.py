"""Blender 3.4 headless check of a ZooWorld FBX export.

    blender -b --factory-startup --python tests/interop/blender_fbx_check.py -- FILE.fbx EXPECTED.json

EXPECTED.json (written by tests/interop/fbx_blender_interop.cpp):
    {"up": "Y" | "Z", "metres_per_unit": m, "fps": f, "first_frame": F, "frame_count": N,
     "bones": [names], "vertex_count": n,
     "frames": [{"index": k, "vertices": [[x, y, z], ...]}, ...]}   # project coordinates, LBS of the baked clip

First the file's record tree is parsed with the add-on's parse_fbx and written again with its encode_bin (the
byte layout Blender, Assimp and the FBX SDK read): the bytes must be identical to FILE.fbx (header, records,
null records, zlib-level-1 arrays, footer). Then FILE.fbx is imported with Blender's own importer (default
options, as a user would) and the check asserts:
  * exactly one armature, holding every bone (and no other), one mesh deformed by it;
  * the armature's action covers the whole clip: Blender frames F + 1 .. F + N (the importer's default
    animation offset is 1 frame: FBX time t lands on frame t * fps + 1);
  * for every listed frame, the evaluated mesh (depsgraph, world coordinates) matches the expected vertices
    within 1e-4 of their bounding-box diagonal, by nearest neighbour both ways (import may reorder vertices).
    Expected vertices are brought into Blender's space independently of Blender's code: FBX Y-up becomes
    Blender Z-up by (x, y, z) -> (x, -z, y), and UnitScaleFactor = 100 * m centimetres scales by m.
Prints one line per frame and a summary; exits 0 on success, 1 on any failure.
"""
import json
import math
import sys
import traceback

import bpy
from mathutils import Matrix, Vector, kdtree

TOLERANCE = 1e-4  # of the bounding-box diagonal


def fail(msg):
    print("BLENDER_FBX_CHECK FAIL: " + msg)
    sys.stdout.flush()
    sys.exit(1)


def to_blender_matrix(up, metres_per_unit):
    if up == "Y":
        axes = Matrix(((1, 0, 0), (0, 0, -1), (0, 1, 0)))
    elif up == "Z":
        axes = Matrix.Identity(3)
    else:
        fail("unknown up axis %r" % up)
    return Matrix.Scale(metres_per_unit, 3) @ axes


def bbox_diagonal(points):
    lo = [min(p[i] for p in points) for i in range(3)]
    hi = [max(p[i] for p in points) for i in range(3)]
    return math.sqrt(sum((hi[i] - lo[i]) ** 2 for i in range(3)))


def max_nearest_distance(src, dst):
    tree = kdtree.KDTree(len(dst))
    for i, p in enumerate(dst):
        tree.insert(p, i)
    tree.balance()
    worst = 0.0
    for p in src:
        _co, _idx, dist = tree.find(p)
        worst = max(worst, dist)
    return worst


def check_same_bytes_as_blenders_encoder(fbx_path):
    import os
    import tempfile
    from io_scene_fbx import encode_bin, parse_fbx

    root, version = parse_fbx.parse(fbx_path)
    adders = {"C": "add_bool", "Y": "add_int16", "I": "add_int32", "L": "add_int64", "F": "add_float32",
              "D": "add_float64", "R": "add_bytes", "S": "add_string", "f": "add_float32_array",
              "d": "add_float64_array", "i": "add_int32_array", "l": "add_int64_array", "b": "add_bool_array",
              "c": "add_byte_array"}

    def convert(elem):
        out = encode_bin.FBXElem(elem.id)
        for value, code in zip(elem.props, elem.props_type):
            getattr(out, adders[chr(code)])(value)
        out.elems.extend(convert(e) for e in elem.elems)
        return out

    with tempfile.TemporaryDirectory() as tmp:
        again = os.path.join(tmp, "again.fbx")
        encode_bin.write(again, convert(root), version)
        with open(again, "rb") as f:
            theirs = f.read()
    with open(fbx_path, "rb") as f:
        ours = f.read()
    if ours != theirs:
        first = next((i for i, (a, b) in enumerate(zip(ours, theirs)) if a != b), min(len(ours), len(theirs)))
        fail("Blender's encode_bin writes the same records differently: %d vs %d bytes, first difference at byte %d"
             % (len(ours), len(theirs), first))
    print("BLENDER_FBX_CHECK re-encoded by Blender's encode_bin: identical (%d bytes, FBX %d)" % (len(ours), version))


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) != 2:
        fail("usage: blender -b --factory-startup --python blender_fbx_check.py -- FILE.fbx EXPECTED.json")
    fbx_path, expected_path = argv
    with open(expected_path) as f:
        exp = json.load(f)

    check_same_bytes_as_blenders_encoder(fbx_path)

    # Factory startup scene: remove its cube, camera and light.
    for ob in list(bpy.data.objects):
        bpy.data.objects.remove(ob, do_unlink=True)

    print("BLENDER_FBX_CHECK importing %s" % fbx_path)
    result = bpy.ops.import_scene.fbx(filepath=fbx_path)
    if result != {"FINISHED"}:
        fail("import_scene.fbx returned %r" % (result,))

    scene = bpy.context.scene
    armatures = [o for o in scene.objects if o.type == "ARMATURE"]
    meshes = [o for o in scene.objects if o.type == "MESH"]
    print("BLENDER_FBX_CHECK objects: %s" % sorted((o.name, o.type) for o in scene.objects))
    if len(armatures) != 1:
        fail("expected exactly one armature, found %d" % len(armatures))
    arm = armatures[0]
    bone_names = sorted(b.name for b in arm.data.bones)
    if bone_names != sorted(exp["bones"]):
        fail("armature bones %s != expected %s" % (bone_names, sorted(exp["bones"])))
    if len(meshes) != 1:
        fail("expected exactly one mesh, found %d" % len(meshes))
    mesh = meshes[0]
    mods = [m for m in mesh.modifiers if m.type == "ARMATURE" and m.object == arm]
    if not mods:
        fail("mesh '%s' has no armature modifier using '%s'" % (mesh.name, arm.name))
    if len(mesh.data.vertices) != exp["vertex_count"]:
        fail("mesh has %d vertices, expected %d" % (len(mesh.data.vertices), exp["vertex_count"]))

    fps = scene.render.fps / scene.render.fps_base
    if abs(fps - exp["fps"]) > 1e-6 * exp["fps"]:
        fail("scene frame rate %g != %g" % (fps, exp["fps"]))
    if arm.animation_data is None or arm.animation_data.action is None:
        fail("the armature has no action")
    action = arm.animation_data.action
    first = exp["first_frame"] + 1
    last = exp["first_frame"] + exp["frame_count"]
    f0, f1 = action.frame_range
    print("BLENDER_FBX_CHECK action '%s' frames %g..%g (expected %d..%d), %d fcurves"
          % (action.name, f0, f1, first, last, len(action.fcurves)))
    if abs(f0 - first) > 1e-3 or abs(f1 - last) > 1e-3:
        fail("action frame range %g..%g, expected %d..%d" % (f0, f1, first, last))
    animated = {fc.data_path.split('"')[1] for fc in action.fcurves if fc.data_path.startswith("pose.bones[")}
    missing = sorted(set(exp["bones"]) - animated)
    if missing:
        fail("bones without animation curves: %s" % missing)
    for fc in action.fcurves:
        if len(fc.keyframe_points) != exp["frame_count"]:
            fail("fcurve %s[%d] has %d keys, expected %d"
                 % (fc.data_path, fc.array_index, len(fc.keyframe_points), exp["frame_count"]))

    G = to_blender_matrix(exp["up"], exp["metres_per_unit"])
    worst_rel = 0.0
    worst_abs = 0.0
    for fr in exp["frames"]:
        bframe = exp["first_frame"] + fr["index"] + 1
        scene.frame_set(bframe)
        depsgraph = bpy.context.evaluated_depsgraph_get()
        ev = mesh.evaluated_get(depsgraph)
        me = ev.to_mesh()
        world = ev.matrix_world.copy()
        got = [world @ v.co for v in me.vertices]
        ev.to_mesh_clear()
        want = [G @ Vector(p) for p in fr["vertices"]]
        if len(got) != len(want):
            fail("frame %d: Blender evaluates %d vertices, expected %d" % (bframe, len(got), len(want)))
        diag = bbox_diagonal(want)
        dev = max(max_nearest_distance(want, got), max_nearest_distance(got, want))
        rel = dev / diag
        worst_rel = max(worst_rel, rel)
        worst_abs = max(worst_abs, dev)
        print("BLENDER_FBX_CHECK frame %d (clip index %d): max deviation %.3e (%.3e of diagonal %.4g)"
              % (bframe, fr["index"], dev, rel, diag))
        if rel > TOLERANCE:
            fail("frame %d deviates by %.3e of the bounding-box diagonal (> %g)" % (bframe, rel, TOLERANCE))
    print("BLENDER_FBX_CHECK OK: %d bones, %d frames, %d vertices; max deviation %.3e (%.3e of the diagonal)"
          % (len(bone_names), exp["frame_count"], exp["vertex_count"], worst_abs, worst_rel))


try:
    main()
except SystemExit:
    raise
except Exception:
    traceback.print_exc()
    fail("exception in the check script")
sys.stdout.flush()
sys.exit(0)
