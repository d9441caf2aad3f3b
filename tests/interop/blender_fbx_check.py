"""Blender 3.4 headless check of a ZooWorld FBX export.

    blender -b --factory-startup --python tests/interop/blender_fbx_check.py -- FILE.fbx EXPECTED.json

EXPECTED.json is described in blender_check_common.py (written by tests/interop/fbx_blender_interop.cpp).

First the file's record tree is parsed with the add-on's parse_fbx and written again with its encode_bin (the
byte layout Blender, Assimp and the FBX SDK read): the bytes must be identical to FILE.fbx (header, records,
null records, zlib-level-1 arrays, footer). Then FILE.fbx is imported with Blender's own importer (default
options, as a user would) and blender_check_common.check_imported_scene asserts one armature with every bone,
the whole frame range (Blender frames F + 1 .. F + N: the importer's default animation offset is 1 frame, FBX
time t lands on frame t * fps + 1), and the evaluated mesh at several frames against the project's own
skinning (Blender converts FBX's Y-up to Z-up, and UnitScaleFactor = 100 * m centimetres scales by m).
Prints one line per frame and a summary; exits 0 on success, 1 on any failure.
"""
import json
import os
import sys
import traceback

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_check_common as common  # noqa: E402

ck = common.Checker("BLENDER_FBX_CHECK")
fail = ck.fail


def check_same_bytes_as_blenders_encoder(fbx_path):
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

    common.remove_startup_objects()

    print("BLENDER_FBX_CHECK importing %s" % fbx_path)
    result = bpy.ops.import_scene.fbx(filepath=fbx_path)
    if result != {"FINISHED"}:
        fail("import_scene.fbx returned %r" % (result,))
    common.check_imported_scene(ck, exp, exp["first_frame"] + 1)


try:
    main()
except SystemExit:
    raise
except Exception:
    traceback.print_exc()
    fail("exception in the check script")
sys.stdout.flush()
sys.exit(0)
