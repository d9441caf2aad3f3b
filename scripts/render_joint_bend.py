# Renders one surface of the joint-bend benchmark (docs/arap.md, "Measured quality") for the README pictures:
#   ZOO_WRITE_BEND_DIR=DIR zoo_bench --benchmark_filter=JointBendQuality   (writes DIR/{bear,cow}_{knee,elbow}_{lbs,dqs,refined}.obj)
#   blender -b --python scripts/render_joint_bend.py -- IN.obj OUT.png CX CY CZ  X Y Z  SCALE  VX VY VZ
# C: the point the orthographic camera looks at; X Y Z: the joint's child joint (gives the bend axis, the default
# view direction); SCALE: the camera's ortho scale; V: the camera's direction from C (optional). Then
#   convert LBS.png DQS.png REFINED.png +append OUT.png
# docs/images/knee_lbs_dqs_refined.png: bear knee, C = 0.49 -0.52 0.05, X = 0.55 -0.52 0.0887, 0.9, V = 0 0 1;
# docs/images/cow_z_up_elbow_lbs_dqs_refined.png: C = 0.095 0.08 -0.1, X = 0.0997 0.0763 -0.18, 0.35, V = 0 1 0.
import bpy, sys, mathutils
argv = sys.argv[sys.argv.index("--") + 1:]
obj_path, out_path = argv[0], argv[1]
c = mathutils.Vector([float(v) for v in argv[2:5]])
child = mathutils.Vector([float(v) for v in argv[5:8]])
scale = float(argv[8])
view = mathutils.Vector([float(v) for v in argv[9:12]]).normalized() if len(argv) > 11 else None
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.obj(filepath=obj_path, axis_forward='Y', axis_up='Z')
ob = bpy.context.selected_objects[0]
bpy.ops.object.shade_smooth()
d = (child - c).normalized()
k = min(range(3), key=lambda i: abs(d[i]))
e = mathutils.Vector([1.0 if i == k else 0.0 for i in range(3)])
axis = view if view is not None else d.cross(e).normalized()
cam_data = bpy.data.cameras.new("cam")
cam_data.type = 'ORTHO'
cam_data.ortho_scale = scale
cam = bpy.data.objects.new("cam", cam_data)
bpy.context.scene.collection.objects.link(cam)
cam.location = c + axis * 5.0
cam.rotation_euler = (c - cam.location).to_track_quat('-Z', 'Y').to_euler()
scene = bpy.context.scene
scene.camera = cam
scene.render.engine = 'BLENDER_WORKBENCH'
scene.display.shading.light = 'STUDIO'
scene.display.shading.color_type = 'SINGLE'
scene.render.resolution_x = 480
scene.render.resolution_y = 480
scene.render.filepath = out_path
bpy.ops.render.render(write_still=True)
