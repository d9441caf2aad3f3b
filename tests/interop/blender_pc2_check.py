"""Blender 3.4 plays ZooWorld's point cache (.pc2) with its built-in Mesh Cache modifier.

    blender -b --factory-startup --python blender_pc2_check.py -- REST.obj CACHE.pc2 FRAME.obj INDEX

REST.obj / CACHE.pc2: `zooworld-cli export PROJECT -o NAME.pc2`; FRAME.obj: frame INDEX (0-based) of the same
clip as an OBJ sequence (`export -o SEQ.obj`, same frames and options). Imports REST.obj without any axis
conversion (forward +Y, up +Z: the file's coordinates as they are), adds a Mesh Cache modifier reading
CACHE.pc2 with the same (identity) axes, goes to scene frame INDEX and compares the evaluated mesh with
FRAME.obj vertex by vertex (same order): within 1e-5 of the bounding-box diagonal (the cache is float32).
Exit status 0 when it matches, 1 otherwise.
"""
import sys

import bpy


def read_obj_vertices(path):
    out = []
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                out.append(tuple(float(x) for x in line.split()[1:4]))
    return out


def main():
    rest, cache, frame_obj, index = sys.argv[sys.argv.index("--") + 1:][:4]
    index = int(index)
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.wm.obj_import(filepath=rest, forward_axis="Y", up_axis="Z")
    objs = [o for o in bpy.context.scene.objects if o.type == "MESH"]
    if len(objs) != 1:
        print("pc2 check: expected one mesh, got", len(objs))
        return 1
    obj = objs[0]
    expected_rest = read_obj_vertices(rest)
    if len(obj.data.vertices) != len(expected_rest):
        print("pc2 check: the rest mesh has", len(obj.data.vertices), "vertices, the file", len(expected_rest))
        return 1
    mod = obj.modifiers.new("cache", "MESH_CACHE")
    mod.cache_format = "PC2"
    mod.filepath = cache
    mod.forward_axis = "POS_Y"
    mod.up_axis = "POS_Z"
    mod.time_mode = "FRAME"
    mod.play_mode = "SCENE"
    mod.frame_start = 0.0
    bpy.context.scene.frame_set(index)
    deps = bpy.context.evaluated_depsgraph_get()
    mesh = obj.evaluated_get(deps).to_mesh()
    expected = read_obj_vertices(frame_obj)
    lo = [min(p[c] for p in expected) for c in range(3)]
    hi = [max(p[c] for p in expected) for c in range(3)]
    diag = sum((h - l) ** 2 for h, l in zip(hi, lo)) ** 0.5
    world = obj.matrix_world
    worst = 0.0
    moved = 0.0
    for v, e, r in zip(mesh.vertices, expected, expected_rest):
        p = world @ v.co
        worst = max(worst, max(abs(p[c] - e[c]) for c in range(3)))
        moved = max(moved, max(abs(e[c] - r[c]) for c in range(3)))
    print("pc2 check: frame %d, %d vertices, max deviation %.3g of the diagonal, frame moved %.3g" %
          (index, len(mesh.vertices), worst / diag, moved / diag))
    if worst > 1e-5 * diag:
        return 1
    if moved < 1e-4 * diag:
        print("pc2 check: the frame does not differ from the rest mesh: nothing was tested")
        return 1
    return 0


sys.exit(main())
