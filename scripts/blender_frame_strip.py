"""Renders frames of a glTF animation in Blender headless (Workbench, orthographic view from the animal's left
with a fixed camera, so that root motion moves the animal across the picture and a planted foot stays put) and
puts them side by side in one PNG. The side is the horizontal perpendicular to the direction the mesh travels
over the frames (or to its longest horizontal extent when it stays in place).

    blender -b --factory-startup --python scripts/blender_frame_strip.py -- FILE.glb OUT.png FRAMES...
"""
import os
import tempfile
import sys

import numpy

if not hasattr(numpy, "bool"):
    numpy.bool = bool

import bpy
from mathutils import Vector

argv = sys.argv[sys.argv.index("--") + 1:]
path, out, frames = argv[0], argv[1], [int(f) for f in argv[2:]]
prefix = os.path.join(tempfile.mkdtemp(), 'f')
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)
scene = bpy.context.scene
mesh = [o for o in scene.objects if o.type == "MESH"][0]
deps = bpy.context.evaluated_depsgraph_get()


def points(frame):
    scene.frame_set(frame)
    ev = mesh.evaluated_get(bpy.context.evaluated_depsgraph_get())
    m = ev.to_mesh()
    pts = [ev.matrix_world @ v.co for v in m.vertices]
    ev.to_mesh_clear()
    return pts


allp = []
cents = []
for f in frames:
    p = points(f)
    allp += p
    cents.append(sum(p, Vector()) / len(p))
lo = Vector([min(p[i] for p in allp) for i in range(3)])
hi = Vector([max(p[i] for p in allp) for i in range(3)])
travel = cents[-1] - cents[0]
travel.z = 0
if travel.length < 1e-6 * (hi - lo).length:
    travel = Vector((1, 0, 0)) if hi.x - lo.x > hi.y - lo.y else Vector((0, 1, 0))
fwd = travel.normalized()
side = Vector((0, 0, 1)).cross(fwd)  # the animal's left
centre = (lo + hi) / 2
size = max(abs((hi - lo).dot(fwd)), (hi.z - lo.z) * 16 / 9) * 1.2
cam_data = bpy.data.cameras.new("cam")
cam_data.type = "ORTHO"
cam_data.ortho_scale = size
cam = bpy.data.objects.new("cam", cam_data)
scene.collection.objects.link(cam)
cam.location = centre + side * (3 * size)  # from the animal's left
cam.rotation_euler = (-side).to_track_quat("-Z", "Y").to_euler()
scene.camera = cam
scene.render.engine = "BLENDER_WORKBENCH"
scene.display.shading.light = "STUDIO"
scene.display.shading.color_type = "SINGLE"
scene.render.resolution_x, scene.render.resolution_y = 320, 180
scene.render.film_transparent = False
scene.world = bpy.data.worlds.new("w")
scene.world.color = (0.15, 0.15, 0.17)
# A ground line: a thin plane at the lowest point.
bpy.ops.mesh.primitive_plane_add(size=1, location=(centre.x, centre.y, lo.z - 0.002 * size))
ground = bpy.context.active_object
ground.scale = (size * 4, size * 4, 1)
for f in frames:
    scene.frame_set(f)
    scene.render.filepath = "%s_%03d.png" % (prefix, f)
    bpy.ops.render.render(write_still=True)
w, h = scene.render.resolution_x, scene.render.resolution_y
strip = numpy.zeros((h, w * len(frames), 4), dtype=numpy.float32)
for k, f in enumerate(frames):
    img = bpy.data.images.load("%s_%03d.png" % (prefix, f))
    strip[:, k * w:(k + 1) * w, :] = numpy.array(img.pixels[:], dtype=numpy.float32).reshape(h, w, 4)
    strip[:, k * w:k * w + 2, :3] = 0.1  # a thin separator
strip[:, :, 3] = 1
res = bpy.data.images.new("strip", w * len(frames), h, alpha=False)
res.pixels = strip.ravel()
res.filepath_raw = out
res.file_format = "PNG"
res.save()
print("wrote", out, "frames", frames, "of", path)
