# blender -b --python tests/data/blender/make_keyed_bones.py -- OUT.glb
# A three-bone arm (upper, lower, hand) skinning a box of three parts, with an action that keys each bone at its
# own frames (60 frames a second, so frame f is step f - 1): upper at frames 1, 31 and 61; lower at 1, 11 and 46;
# hand at 21 and 61 only. Exported with export_force_sampling=False, so the file's channels hold exactly those key
# times (LINEAR), as Blender keyed them. tests/cli/blender_keys_test.sh imports it and plays it against three.js;
# the .glb is committed beside this script (CI runs no Blender).
import math
import sys

import bpy

out = sys.argv[sys.argv.index("--") + 1]
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = 60
scene.frame_start, scene.frame_end = 1, 61

arm_data = bpy.data.armatures.new("arm")
rig = bpy.data.objects.new("rig", arm_data)
scene.collection.objects.link(rig)
bpy.context.view_layer.objects.active = rig
bpy.ops.object.mode_set(mode="EDIT")
bones = {}
for name, head, tail, parent in (("upper", (0, 0, 0), (0, 0, 1), None), ("lower", (0, 0, 1), (0, 0, 2), "upper"),
                                 ("hand", (0, 0, 2), (0, 0, 2.5), "lower")):
    b = arm_data.edit_bones.new(name)
    b.head, b.tail = head, tail
    if parent:
        b.parent = bones[parent]
        b.use_connect = True
    bones[name] = b
bpy.ops.object.mode_set(mode="OBJECT")

# A box from z = 0 to 2.5 in three parts, each weighted wholly to one bone.
verts, faces, groups = [], [], []
for part, (z0, z1) in enumerate(((0, 1), (1, 2), (2, 2.5))):
    base = len(verts)
    for z in (z0, z1):
        verts += [(-0.2, -0.2, z), (0.2, -0.2, z), (0.2, 0.2, z), (-0.2, 0.2, z)]
    faces += [(base + 0, base + 1, base + 2, base + 3), (base + 4, base + 7, base + 6, base + 5),
              (base + 0, base + 4, base + 5, base + 1), (base + 1, base + 5, base + 6, base + 2),
              (base + 2, base + 6, base + 7, base + 3), (base + 3, base + 7, base + 4, base + 0)]
    groups.append(range(base, base + 8))
mesh = bpy.data.meshes.new("box")
mesh.from_pydata(verts, [], faces)
box = bpy.data.objects.new("box", mesh)
scene.collection.objects.link(box)
for name, vs in zip(("upper", "lower", "hand"), groups):
    box.vertex_groups.new(name=name).add(list(vs), 1.0, "REPLACE")
box.parent = rig
box.modifiers.new("skin", "ARMATURE").object = rig

action = bpy.data.actions.new("keyed")
rig.animation_data_create().action = action
for name, keys in (("upper", ((1, 0), (31, 40), (61, 0))), ("lower", ((1, 0), (11, -30), (46, 60))),
                   ("hand", ((21, 0), (61, 45)))):
    pb = rig.pose.bones[name]
    pb.rotation_mode = "QUATERNION"
    for frame, degrees in keys:
        a = math.radians(degrees) / 2
        pb.rotation_quaternion = (math.cos(a), math.sin(a), 0, 0)  # about the bone's x
        pb.keyframe_insert("rotation_quaternion", frame=frame)
for fc in action.fcurves:
    for k in fc.keyframe_points:
        k.interpolation = "LINEAR"

bpy.ops.export_scene.gltf(filepath=out, export_format="GLB", export_animations=True, export_force_sampling=False,
                          export_apply=False)
