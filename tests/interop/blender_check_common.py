"""What the Blender 3.4 interop checks of the exporters (blender_fbx_check.py, blender_gltf_check.py) share.

The expected-data JSON (written by interop_scenes.h's write_expected_json):
    {"up": "Y" | "Z", "metres_per_unit": m, "fps": f, "first_frame": F, "frame_count": N,
     "bones": [names], "vertex_count": n,
     "frames": [{"index": k, "vertices": [[x, y, z], ...]}, ...]}   # project coordinates, LBS of the baked clip

check_imported_scene asserts, after an importer ran:
  * exactly one armature, holding every bone (and no other), one mesh deformed by it with the right vertex count;
  * the armature's action covers the whole clip: Blender frames first .. first + N - 1, every bone animated,
    every fcurve with one key per baked frame;
  * for every listed frame, the evaluated mesh (depsgraph, world coordinates) matches the expected vertices
    within 1e-4 of their bounding-box diagonal, by nearest neighbour both ways (import may reorder vertices).
    Expected vertices are brought into Blender's space independently of the exporters' code: a Y-up file
    becomes Blender Z-up by (x, y, z) -> (x, -z, y) (FBX's and glTF's importers both do that; for a Z-up
    scene the glTF exporter's (x, y, z) -> (x, z, -y) and this cancel), and the unit scale m makes metres.
"""
import math
import sys

import bpy
from mathutils import Matrix, Vector, kdtree

TOLERANCE = 1e-4  # of the bounding-box diagonal


class Checker:
    def __init__(self, prefix):
        self.prefix = prefix

    def say(self, msg):
        print("%s %s" % (self.prefix, msg))
        sys.stdout.flush()

    def fail(self, msg):
        print("%s FAIL: %s" % (self.prefix, msg))
        sys.stdout.flush()
        sys.exit(1)


# The file's up axis -> Blender's Z up, as Blender's importers turn it (FBX: the RIGHT_HAND_AXES entry the file
# declares, (up, front) = (Y, -Z), (Z, Y), (-Y, Z), (-Z, -Y), (X, Z), (-X, -Z); glTF: always Y-up on disk).
BLENDER_FROM_UP = {
    "Y": ((1, 0, 0), (0, 0, -1), (0, 1, 0)),    # (x, y, z) -> (x, -z, y)
    "Z": ((1, 0, 0), (0, 1, 0), (0, 0, 1)),
    "-Y": ((1, 0, 0), (0, 0, 1), (0, -1, 0)),   # (x, y, z) -> (x, z, -y)
    "-Z": ((1, 0, 0), (0, -1, 0), (0, 0, -1)),  # (x, y, z) -> (x, -y, -z)
    "X": ((0, 1, 0), (0, 0, 1), (1, 0, 0)),     # (x, y, z) -> (y, z, x)
    "-X": ((0, 1, 0), (0, 0, -1), (-1, 0, 0)),  # (x, y, z) -> (y, -z, -x)
}


def to_blender_matrix(up, metres_per_unit, fail):
    if up not in BLENDER_FROM_UP:
        fail("unknown up axis %r" % up)
    return Matrix.Scale(metres_per_unit, 3) @ Matrix(BLENDER_FROM_UP[up])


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


def remove_startup_objects():
    """The factory startup scene's cube, camera and light."""
    for ob in list(bpy.data.objects):
        bpy.data.objects.remove(ob, do_unlink=True)


def check_imported_scene(ck, exp, first_blender_frame):
    """Asserts the imported scene matches `exp`; clip index k is Blender frame first_blender_frame + k.
    Returns (worst absolute deviation, worst deviation relative to the diagonal)."""
    scene = bpy.context.scene
    armatures = [o for o in scene.objects if o.type == "ARMATURE"]
    meshes = [o for o in scene.objects if o.type == "MESH"]
    ck.say("objects: %s" % sorted((o.name, o.type) for o in scene.objects))
    if len(armatures) != 1:
        ck.fail("expected exactly one armature, found %d" % len(armatures))
    arm = armatures[0]
    bone_names = sorted(b.name for b in arm.data.bones)
    if bone_names != sorted(exp["bones"]):
        ck.fail("armature bones %s != expected %s" % (bone_names, sorted(exp["bones"])))
    if len(meshes) != 1:
        ck.fail("expected exactly one mesh, found %d" % len(meshes))
    mesh = meshes[0]
    mods = [m for m in mesh.modifiers if m.type == "ARMATURE" and m.object == arm]
    if not mods:
        ck.fail("mesh '%s' has no armature modifier using '%s'" % (mesh.name, arm.name))
    if len(mesh.data.vertices) != exp["vertex_count"]:
        ck.fail("mesh has %d vertices, expected %d" % (len(mesh.data.vertices), exp["vertex_count"]))

    fps = scene.render.fps / scene.render.fps_base
    if abs(fps - exp["fps"]) > 1e-6 * exp["fps"]:
        ck.fail("scene frame rate %g != %g" % (fps, exp["fps"]))
    if arm.animation_data is None or arm.animation_data.action is None:
        ck.fail("the armature has no action")
    action = arm.animation_data.action
    first = first_blender_frame
    last = first_blender_frame + exp["frame_count"] - 1
    f0, f1 = action.frame_range
    ck.say("action '%s' frames %g..%g (expected %d..%d), %d fcurves"
           % (action.name, f0, f1, first, last, len(action.fcurves)))
    if abs(f0 - first) > 1e-3 or abs(f1 - last) > 1e-3:
        ck.fail("action frame range %g..%g, expected %d..%d" % (f0, f1, first, last))
    animated = {fc.data_path.split('"')[1] for fc in action.fcurves if fc.data_path.startswith("pose.bones[")}
    missing = sorted(set(exp["bones"]) - animated)
    if missing:
        ck.fail("bones without animation curves: %s" % missing)
    for fc in action.fcurves:
        if len(fc.keyframe_points) != exp["frame_count"]:
            ck.fail("fcurve %s[%d] has %d keys, expected %d"
                    % (fc.data_path, fc.array_index, len(fc.keyframe_points), exp["frame_count"]))

    G = to_blender_matrix(exp["up"], exp["metres_per_unit"], ck.fail)
    worst_rel = 0.0
    worst_abs = 0.0
    for fr in exp["frames"]:
        bframe = first_blender_frame + fr["index"]
        scene.frame_set(bframe)
        depsgraph = bpy.context.evaluated_depsgraph_get()
        ev = mesh.evaluated_get(depsgraph)
        me = ev.to_mesh()
        world = ev.matrix_world.copy()
        got = [world @ v.co for v in me.vertices]
        ev.to_mesh_clear()
        want = [G @ Vector(p) for p in fr["vertices"]]
        if len(got) != len(want):
            ck.fail("frame %d: Blender evaluates %d vertices, expected %d" % (bframe, len(got), len(want)))
        diag = bbox_diagonal(want)
        dev = max(max_nearest_distance(want, got), max_nearest_distance(got, want))
        rel = dev / diag
        worst_rel = max(worst_rel, rel)
        worst_abs = max(worst_abs, dev)
        ck.say("frame %d (clip index %d): max deviation %.3e (%.3e of diagonal %.4g)"
               % (bframe, fr["index"], dev, rel, diag))
        if rel > TOLERANCE:
            ck.fail("frame %d deviates by %.3e of the bounding-box diagonal (> %g)" % (bframe, rel, TOLERANCE))
    ck.say("OK: %d bones, %d frames, %d vertices; max deviation %.3e (%.3e of the diagonal)"
           % (len(bone_names), exp["frame_count"], exp["vertex_count"], worst_abs, worst_rel))
    return worst_abs, worst_rel
