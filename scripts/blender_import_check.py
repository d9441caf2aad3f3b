"""Imports glTF / FBX files in Blender headless (as a user would: File > Import > glTF 2.0 / FBX, default options),
each into an empty scene, and checks that each holds one armature with the expected number of bones, one skinned
mesh, an action over exactly the expected number of frames, finite evaluated vertices on its first, middle and
last frame, and that the mesh moves (the middle frame is not the first frame's pose).

    blender -b --factory-startup --python scripts/blender_import_check.py -- FILE BONES FRAMES FPS [FILE BONES FRAMES FPS ...]

FILE is .glb / .gltf / .fbx. Many files in one Blender process (Blender's start-up is most of the time of one
check). Prints one line per file (BLENDER_IMPORT_CHECK OK ... or BLENDER_IMPORT_CHECK FAIL ...) and a summary;
exits 0 when every file passed, 1 otherwise. Used by scripts/make_zoo.sh (and so by the interop.zoo_gaits test).
"""
import math
import sys

import numpy

# Blender 3.4's glTF importer calls numpy.bool, which Debian's numpy 1.24 removed.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

import bpy


class CheckFailed(Exception):
    pass


def evaluated_vertices(obj, frame):
    bpy.context.scene.frame_set(frame)
    deps = bpy.context.evaluated_depsgraph_get()
    ev = obj.evaluated_get(deps)
    m = ev.to_mesh()
    co = [tuple(v.co) for v in m.vertices]
    ev.to_mesh_clear()
    return co


def check(path, bones, frames, fps):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.context.scene.render.fps = int(round(fps))
    if path.lower().endswith(".fbx"):
        bpy.ops.import_scene.fbx(filepath=path)
    else:
        bpy.ops.import_scene.gltf(filepath=path)
    arms = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]
    meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
    if len(arms) != 1 or len(meshes) != 1:
        raise CheckFailed("expected one armature and one mesh, found %d and %d" % (len(arms), len(meshes)))
    if len(arms[0].data.bones) != bones:
        raise CheckFailed("%d bones, expected %d" % (len(arms[0].data.bones), bones))
    if not any(m.type == "ARMATURE" and m.object == arms[0] for m in meshes[0].modifiers):
        raise CheckFailed("the mesh is not skinned to the armature (no Armature modifier)")
    act = arms[0].animation_data.action if arms[0].animation_data else None
    if act is None:
        raise CheckFailed("the armature has no action")
    first, last = act.frame_range
    if round(last - first) + 1 != frames:
        raise CheckFailed("the action covers frames %g..%g (%d frames), expected %d frames" %
                          (first, last, round(last - first) + 1, frames))
    mid = int(round((first + last) / 2))
    poses = {}
    for f in (int(round(first)), mid, int(round(last))):
        co = evaluated_vertices(meshes[0], f)
        if not all(math.isfinite(c) for v in co for c in v):
            raise CheckFailed("frame %d has a non-finite vertex" % f)
        poses[f] = co
    a, b = poses[int(round(first))], poses[mid]
    moved = max(max(abs(p[k] - q[k]) for k in range(3)) for p, q in zip(a, b))
    if moved <= 0:
        raise CheckFailed("the mesh does not move between frames %d and %d" % (first, mid))
    return "%d bones, frames %g..%g, %d vertices" % (bones, first, last, len(meshes[0].data.vertices))


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if not argv or len(argv) % 4 != 0:
        print("BLENDER_IMPORT_CHECK FAIL usage: blender -b --factory-startup --python blender_import_check.py -- "
              "FILE BONES FRAMES FPS [FILE BONES FRAMES FPS ...]")
        sys.stdout.flush()
        sys.exit(1)
    failures = 0
    for i in range(0, len(argv), 4):
        path = argv[i]
        try:
            print("BLENDER_IMPORT_CHECK OK %s: %s" % (path, check(path, int(argv[i + 1]), int(argv[i + 2]),
                                                                 float(argv[i + 3]))))
        except Exception as e:  # an importer's exception is a failed check of that file, not of the others
            failures += 1
            print("BLENDER_IMPORT_CHECK FAIL %s: %s" % (path, e))
        sys.stdout.flush()
    print("BLENDER_IMPORT_CHECK %s: %d of %d file(s) passed" %
          ("OK" if failures == 0 else "FAIL", len(argv) // 4 - failures, len(argv) // 4))
    sys.stdout.flush()
    sys.exit(1 if failures else 0)


main()
