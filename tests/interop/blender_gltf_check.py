"""Blender 3.4 headless check of a ZooWorld glTF export.

    blender -b --factory-startup --python tests/interop/blender_gltf_check.py -- FILE.glb|FILE.gltf EXPECTED.json

EXPECTED.json is described in blender_check_common.py (written by tests/interop/gltf_interop.cpp). The file is
imported with Blender's own glTF importer (default options, as a user would) after setting the scene's frame
rate to the clip's (glTF stores seconds; Blender's importer puts time t on frame t * scene fps, without the
FBX importer's one-frame offset), and blender_check_common.check_imported_scene asserts one armature with every
bone, the whole frame range, and the evaluated mesh at several frames against the project's own skinning.
Prints one line per frame and a summary; exits 0 on success, 1 on any failure.
"""
import json
import os
import sys
import traceback

import numpy

# Blender 3.4's glTF importer calls numpy.bool, which Debian's numpy 1.24 removed.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_check_common as common  # noqa: E402

ck = common.Checker("BLENDER_GLTF_CHECK")


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) != 2:
        ck.fail("usage: blender -b --factory-startup --python blender_gltf_check.py -- FILE.glb EXPECTED.json")
    path, expected_path = argv
    with open(expected_path) as f:
        exp = json.load(f)
    fps = exp["fps"]
    if abs(fps - round(fps)) > 1e-9:
        ck.fail("the check needs an integer frame rate (Blender's importer ignores fps_base), got %g" % fps)

    common.remove_startup_objects()
    scene = bpy.context.scene
    scene.render.fps = int(round(fps))
    scene.render.fps_base = 1.0

    ck.say("importing %s" % path)
    result = bpy.ops.import_scene.gltf(filepath=path)
    if result != {"FINISHED"}:
        ck.fail("import_scene.gltf returned %r" % (result,))
    common.check_imported_scene(ck, exp, exp["first_frame"])


try:
    main()
except SystemExit:
    raise
except Exception:
    traceback.print_exc()
    ck.fail("exception in the check script")
sys.stdout.flush()
sys.exit(0)
