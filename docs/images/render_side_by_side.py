"""Renders OBJ files side by side with Blender's Workbench engine (README pictures of docs/arap.md).

    blender -b --factory-startup --python render_side_by_side.py -- OUT.png CENTRE_X,Y,Z RADIUS VIEW_X,Y,Z A.obj B.obj ...

Each mesh is imported without axis conversion, shown in its own viewport-sized tile, cameras looking at
CENTRE (the bent joint) from direction VIEW, framing RADIUS around it.
"""
import sys

import bpy
from mathutils import Vector

args = sys.argv[sys.argv.index("--") + 1:]
out, centre, radius, view = args[0], Vector([float(x) for x in args[1].split(",")]), float(args[2]), \
    Vector([float(x) for x in args[3].split(",")]).normalized()
objs = args[4:]
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.engine = "BLENDER_WORKBENCH"
scene.display.shading.light = "STUDIO"
scene.display.shading.color_type = "SINGLE"
scene.display.shading.show_cavity = True
scene.render.resolution_x, scene.render.resolution_y = 480, 480
scene.render.film_transparent = False
tiles = []
for k, path in enumerate(objs):
    bpy.ops.wm.obj_import(filepath=path, forward_axis="Y", up_axis="Z")
    obj = bpy.context.selected_objects[0]
    for p in obj.data.polygons:
        p.use_smooth = True
    cam_data = bpy.data.cameras.new("cam%d" % k)
    cam_data.type = "ORTHO"
    cam_data.ortho_scale = 2.2 * radius
    cam = bpy.data.objects.new("cam%d" % k, cam_data)
    scene.collection.objects.link(cam)
    cam.location = centre + view * (10 * radius)
    cam.rotation_euler = (-view).to_track_quat("-Z", "Y").to_euler()
    # Only this object visible in this tile.
    for o in scene.objects:
        if o.type == "MESH":
            o.hide_render = o is not obj
    scene.camera = cam
    tile = "%s.%d.png" % (out, k)
    scene.render.filepath = tile
    bpy.ops.render.render(write_still=True)
    tiles.append(tile)
# Paste the tiles into one image.
imgs = [bpy.data.images.load(t) for t in tiles]
w, h = imgs[0].size
res = bpy.data.images.new("sbs", width=w * len(imgs), height=h)
px = [0.0] * (w * len(imgs) * h * 4)
for k, im in enumerate(imgs):
    src = list(im.pixels)
    for y in range(h):
        row = src[y * w * 4:(y + 1) * w * 4]
        start = (y * w * len(imgs) + k * w) * 4
        px[start:start + w * 4] = row
res.pixels = px
res.filepath_raw = out
res.file_format = "PNG"
res.save()
