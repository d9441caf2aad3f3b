"""Blender 3.4 headless: makes a rig as an animator would and exports it for ZooWorld's importer test.

    blender -b --factory-startup --python tests/interop/blender_rig_export.py -- OUT_DIR

Builds a bent quadruped-ish body (a subdivided cylinder along Blender's Y axis with a neck going up), an armature
(a connected spine chain, a neck and head going up, a disconnected tail bone), parents the mesh to it with
automatic weights (bone heat), keys a few bone rotations over frames 1..12, and writes
    OUT_DIR/rig.glb  (glTF exporter, default options)
    OUT_DIR/rig.fbx  (FBX exporter, default options: Y up, leaf "_end" bones)
    OUT_DIR/rig.json {"vertices": [[x, y, z], ...] world, Blender frame, at rest,
                      "weights": [{bone: w, ...}, ...] the vertex groups,
                      "bones": {name: {"head": [..], "tail": [..], "parent": name|null}},
                      "posed": [[x, y, z], ...] the evaluated mesh at the last frame, "frames": [1, 12], "fps": 24}
Exits 0 on success, 1 on failure.
"""
import json
import os
import sys
import traceback

import numpy

# Blender 3.4's glTF exporter and importer call numpy.bool, which Debian's numpy 1.24 removed.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

import bmesh
import bpy
from mathutils import Euler, Vector


def main(out_dir):
    for ob in list(bpy.data.objects):
        bpy.data.objects.remove(ob, do_unlink=True)
    scene = bpy.context.scene
    scene.render.fps = 24
    scene.frame_start, scene.frame_end = 1, 12

    # The body: a capsule along +Y (tail at -Y), a neck up at the front.
    bm = bmesh.new()
    bmesh.ops.create_cone(bm, cap_ends=True, segments=16, radius1=0.3, radius2=0.3, depth=2.0)
    bmesh.ops.rotate(bm, verts=bm.verts, cent=(0, 0, 0), matrix=Euler((1.5707963, 0, 0)).to_matrix())
    for _ in range(3):
        edges = [e for e in bm.edges if abs(e.verts[0].co.y - e.verts[1].co.y) > 1e-6]
        bmesh.ops.subdivide_edges(bm, edges=edges, cuts=1, use_grid_fill=True)
    for v in bm.verts:  # the front end bends up into a neck
        if v.co.y > 0.4:
            t = (v.co.y - 0.4) / 0.6
            v.co.z += 0.8 * t * t
    mesh = bpy.data.meshes.new("body")
    bm.to_mesh(mesh)
    bm.free()
    body = bpy.data.objects.new("body", mesh)
    scene.collection.objects.link(body)

    arm_data = bpy.data.armatures.new("Armature")
    arm = bpy.data.objects.new("Armature", arm_data)
    scene.collection.objects.link(arm)
    bpy.context.view_layer.objects.active = arm
    bpy.ops.object.mode_set(mode="EDIT")
    eb = arm_data.edit_bones

    def bone(name, head, tail, parent=None, connected=True):
        b = eb.new(name)
        b.head, b.tail = Vector(head), Vector(tail)
        if parent:
            b.parent = eb[parent]
            b.use_connect = connected
        return b

    bone("hips", (0, -0.6, 0), (0, -0.1, 0))
    bone("spine", (0, -0.1, 0), (0, 0.4, 0), "hips")
    bone("neck", (0, 0.4, 0), (0, 0.8, 0.3), "spine")
    bone("head", (0, 0.8, 0.3), (0, 1.0, 0.8), "neck")
    bone("tail", (0, -0.65, 0.05), (0, -1.0, 0.1), "hips", connected=False)
    bpy.ops.object.mode_set(mode="OBJECT")

    bpy.ops.object.select_all(action="DESELECT")
    body.select_set(True)
    arm.select_set(True)
    bpy.context.view_layer.objects.active = arm
    bpy.ops.object.parent_set(type="ARMATURE_AUTO")

    # A little motion: the neck nods, the tail wags.
    bpy.ops.object.mode_set(mode="POSE")
    for frame, nod, wag in ((1, 0.0, 0.0), (6, 0.4, 0.3), (12, -0.2, -0.3)):
        scene.frame_set(frame)
        pb = arm.pose.bones
        pb["neck"].rotation_mode = "XYZ"
        pb["neck"].rotation_euler = Euler((nod, 0, 0))
        pb["neck"].keyframe_insert("rotation_euler", frame=frame)
        pb["tail"].rotation_mode = "XYZ"
        pb["tail"].rotation_euler = Euler((0, 0, wag))
        pb["tail"].keyframe_insert("rotation_euler", frame=frame)
    bpy.ops.object.mode_set(mode="OBJECT")

    scene.frame_set(1)
    groups = {g.index: g.name for g in body.vertex_groups}
    rest = [list(body.matrix_world @ v.co) for v in body.data.vertices]
    weights = [{groups[g.group]: g.weight for g in v.groups if g.weight > 0} for v in body.data.vertices]
    bones = {}
    for b in arm.data.bones:
        bones[b.name] = {"head": list(arm.matrix_world @ b.head_local), "tail": list(arm.matrix_world @ b.tail_local),
                         "parent": b.parent.name if b.parent else None}
    scene.frame_set(12)
    deps = bpy.context.evaluated_depsgraph_get()
    ev = body.evaluated_get(deps)
    posed = [list(ev.matrix_world @ v.co) for v in ev.to_mesh().vertices]
    ev.to_mesh_clear()
    scene.frame_set(1)

    bpy.ops.object.select_all(action="SELECT")
    bpy.ops.export_scene.gltf(filepath=os.path.join(out_dir, "rig.glb"), export_format="GLB")
    bpy.ops.export_scene.fbx(filepath=os.path.join(out_dir, "rig.fbx"))
    with open(os.path.join(out_dir, "rig.json"), "w") as f:
        json.dump({"vertices": rest, "weights": weights, "bones": bones, "posed": posed, "frames": [1, 12],
                   "fps": 24}, f)
    print("BLENDER_RIG_EXPORT: %d vertices, %d bones, wrote rig.glb, rig.fbx" % (len(rest), len(bones)))


if __name__ == "__main__":
    try:
        main(sys.argv[sys.argv.index("--") + 1])
    except Exception:
        traceback.print_exc()
        sys.exit(1)
    sys.exit(0)
