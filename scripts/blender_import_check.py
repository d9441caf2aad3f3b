"""Imports a glTF or FBX file in Blender headless (as a user would: File > Import > glTF 2.0 / FBX, default options) and checks
that it holds one armature with the expected number of bones, a skinned mesh, an action covering the expected
frame range, and finite evaluated vertices on its first, middle and last frame.

    blender -b --factory-startup --python scripts/blender_import_check.py -- FILE.glb|FILE.fbx BONES FRAMES FPS

Prints one summary line; exits 0 on success, 1 on failure. Used by scripts/make_zoo.sh.
"""
import math
import sys

import numpy

# Blender 3.4's glTF importer calls numpy.bool, which Debian's numpy 1.24 removed.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

import bpy


def fail(msg):
    print("BLENDER_IMPORT_CHECK FAIL " + msg)
    sys.stdout.flush()
    sys.exit(1)


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) != 4:
        fail("usage: blender -b --factory-startup --python blender_import_check.py -- FILE.glb BONES FRAMES FPS")
    path, bones, frames, fps = argv[0], int(argv[1]), int(argv[2]), float(argv[3])
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.context.scene.render.fps = int(round(fps))
    if path.lower().endswith(".fbx"):
        bpy.ops.import_scene.fbx(filepath=path)
    else:
        bpy.ops.import_scene.gltf(filepath=path)
    arms = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]
    meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
    if len(arms) != 1 or len(meshes) != 1:
        fail("%s: expected one armature and one mesh, found %d and %d" % (path, len(arms), len(meshes)))
    if len(arms[0].data.bones) != bones:
        fail("%s: %d bones, expected %d" % (path, len(arms[0].data.bones), bones))
    act = arms[0].animation_data.action if arms[0].animation_data else None
    if act is None:
        fail("%s: the armature has no action" % path)
    first, last = act.frame_range
    if last - first + 1 < frames - 1:
        fail("%s: action covers frames %g..%g, expected %d frames" % (path, first, last, frames))
    deps = bpy.context.evaluated_depsgraph_get()
    for f in (int(first), int((first + last) / 2), int(last)):
        bpy.context.scene.frame_set(f)
        ev = meshes[0].evaluated_get(deps)
        m = ev.to_mesh()
        if not all(math.isfinite(c) for v in m.vertices for c in v.co):
            fail("%s: frame %d has a non-finite vertex" % (path, f))
        ev.to_mesh_clear()
    print("BLENDER_IMPORT_CHECK OK %s: %d bones, frames %g..%g, %d vertices" %
          (path, bones, first, last, len(meshes[0].data.vertices)))


main()
