# blender -b --python tests/data/blender/make_mocap_rig.py -- OUT_DIR
# A small humanoid armature "rig" (hips, spine, neck, upper_arm.L, forearm.L, upper_arm.R, thigh.L, shin.L,
# thigh.R; no mesh) with an action "dance" of 40 frames (0 to 39) at 30 a second: every bone at rest at frame 0,
# then turned by keys on its own frames, the hips also moved. Blender exports the same action twice: as FBX
# (rig.fbx, baked at every frame, no leaf bones, nothing simplified; Blender's units, centimetres, and its z-up
# turned into the armature's node) and as glTF (rig.glb, sampled at every frame). tests/cli/fbx_import_test.sh
# imports the FBX with keyframer-import onto rig.glb's scene and checks it against the glTF import of rig.glb (to
# 1e-4); both files are committed beside this script (CI runs no Blender).
import math
import os
import sys

import bpy

out = sys.argv[sys.argv.index("--") + 1]
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = 30
scene.frame_start, scene.frame_end = 0, 39  # frame 0 at time 0 in both files

arm_data = bpy.data.armatures.new("rig")
rig = bpy.data.objects.new("rig", arm_data)
scene.collection.objects.link(rig)
bpy.context.view_layer.objects.active = rig
bpy.ops.object.mode_set(mode="EDIT")
bones = {}
# Blender is z up; both exports turn it to y up.
for name, head, tail, parent in (
        ("hips", (0, 0, 1.0), (0, 0, 1.15), None),
        ("spine", (0, 0, 1.15), (0, 0, 1.5), "hips"),
        ("neck", (0, 0, 1.5), (0, 0, 1.65), "spine"),
        ("upper_arm.L", (0.15, 0, 1.45), (0.45, 0, 1.3), "spine"),
        ("forearm.L", (0.45, 0, 1.3), (0.7, 0.05, 1.1), "upper_arm.L"),
        ("upper_arm.R", (-0.15, 0, 1.45), (-0.45, 0, 1.3), "spine"),
        ("thigh.L", (0.1, 0, 1.0), (0.1, 0.02, 0.55), "hips"),
        ("shin.L", (0.1, 0.02, 0.55), (0.1, 0, 0.08), "thigh.L"),
        ("thigh.R", (-0.1, 0, 1.0), (-0.1, 0.02, 0.55), "hips")):
    b = arm_data.edit_bones.new(name)
    b.head, b.tail = head, tail
    if parent:
        b.parent = bones[parent]
        b.use_connect = tuple(bones[parent].tail) == head
    bones[name] = b
bpy.ops.object.mode_set(mode="OBJECT")

action = bpy.data.actions.new("dance")
rig.animation_data_create().action = action
keys = {
    "hips": ((1, (0, 0, 1), 0), (15, (0, 0, 1), 25), (40, (0, 0, 1), -10)),
    "spine": ((1, (1, 0, 0), 0), (20, (1, 0.3, 0), 20), (40, (1, 0, 0), -5)),
    "neck": ((1, (0, 1, 0), 0), (30, (0, 1, 0), 30)),
    "upper_arm.L": ((1, (0, 1, 0), 0), (12, (0, 1, 0.5), -50), (28, (0, 1, 0), 20), (40, (0, 1, 0), 0)),
    "forearm.L": ((1, (1, 0, 0), 0), (22, (1, 0, 0), 70), (40, (1, 0, 0), 10)),
    "upper_arm.R": ((1, (0, 1, 0), 0), (18, (0.2, 1, 0), 45), (40, (0, 1, 0), 0)),
    "thigh.L": ((1, (1, 0, 0), 0), (10, (1, 0, 0), -35), (30, (1, 0, 0), 25), (40, (1, 0, 0), 0)),
    "shin.L": ((1, (1, 0, 0), 0), (10, (1, 0, 0), 40), (30, (1, 0, 0), 5)),
    "thigh.R": ((1, (1, 0, 0), 0), (20, (1, 0.1, 0), 30), (40, (1, 0, 0), -20)),
}
for name, ks in keys.items():
    pb = rig.pose.bones[name]
    pb.rotation_mode = "QUATERNION"
    for frame, axis, degrees in ks:
        frame -= 1  # the frames above count from 1
        n = math.sqrt(sum(c * c for c in axis))
        a = math.radians(degrees) / 2
        pb.rotation_quaternion = (math.cos(a),) + tuple(math.sin(a) * c / n for c in axis)
        pb.keyframe_insert("rotation_quaternion", frame=frame)
hips = rig.pose.bones["hips"]
for frame, loc in ((0, (0, 0, 0)), (19, (0.2, 0.1, -0.05)), (39, (0.4, 0, 0))):
    hips.location = loc
    hips.keyframe_insert("location", frame=frame)

# FBX writes each bone's transform as posed at the current frame, and the importer reads that as the rest: frame 0,
# where every key above is the rest pose.
scene.frame_set(0)
os.makedirs(out, exist_ok=True)
bpy.ops.export_scene.fbx(filepath=os.path.join(out, "rig.fbx"), object_types={"ARMATURE"}, add_leaf_bones=False,
                         bake_anim=True, bake_anim_use_all_actions=False, bake_anim_use_nla_strips=False,
                         bake_anim_force_startend_keying=True, bake_anim_step=1.0, bake_anim_simplify_factor=0.0)
bpy.ops.export_scene.gltf(filepath=os.path.join(out, "rig.glb"), export_format="GLB", export_animations=True,
                          export_force_sampling=True, export_frame_step=1)
