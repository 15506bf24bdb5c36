#!/usr/bin/env python3
"""Writes assets/motion/cmu_walk.bvh: a walk on a skeleton with the CMU motion capture library's 31 joint names and
hierarchy (Hips, LHipJoint, LeftUpLeg, ..., RThumb), in T-pose at rest, sampled at 120 frames a second.

The motion is made here from sines (two strides a cycle, legs and arms swinging against each other, the hips
bobbing and turning, the body moving forward along +z), so the file is ours to ship. Channels as the CMU files
have them: the root Xposition Yposition Zposition Zrotation Yrotation Xrotation, every other joint Zrotation
Yrotation Xrotation. Units are the CMU files' (the hips about 17 above the toes).

    python3 tools/mocap/make_walk_bvh.py assets/motion/cmu_walk.bvh [SECONDS [NOISE_DEGREES]]

With NOISE_DEGREES, every rotation channel gets Gaussian noise of that deviation (seeded: the same file each
time), and the root's position a hundredth of a unit per degree: a take as a capture system gives it, for the
benchmarks (tools/bench/mocap_import.sh).
"""
import math
import random
import sys

# (name, parent, offset): the CMU hierarchy, left at +x, facing +z, legs straight down, arms straight out. The
# root's OFFSET is its height at rest (a frame's position channels are added to it), so the rest pose stands on
# y = 0.
JOINTS = [
    ("Hips", None, (0, 17.3, 0)),
    ("LHipJoint", "Hips", (0, 0, 0)),
    ("LeftUpLeg", "LHipJoint", (1.6, -0.6, 0)),
    ("LeftLeg", "LeftUpLeg", (0, -7.2, 0)),
    ("LeftFoot", "LeftLeg", (0, -7.4, 0)),
    ("LeftToeBase", "LeftFoot", (0, -1.1, 2.1)),
    ("RHipJoint", "Hips", (0, 0, 0)),
    ("RightUpLeg", "RHipJoint", (-1.6, -0.6, 0)),
    ("RightLeg", "RightUpLeg", (0, -7.2, 0)),
    ("RightFoot", "RightLeg", (0, -7.4, 0)),
    ("RightToeBase", "RightFoot", (0, -1.1, 2.1)),
    ("LowerBack", "Hips", (0, 0.4, 0)),
    ("Spine", "LowerBack", (0, 2.0, 0)),
    ("Spine1", "Spine", (0, 2.0, 0)),
    ("Neck", "Spine1", (0, 2.4, 0)),
    ("Neck1", "Neck", (0, 0.9, 0)),
    ("Head", "Neck1", (0, 0.9, 0)),
    ("LeftShoulder", "Spine1", (0.4, 1.9, 0)),
    ("LeftArm", "LeftShoulder", (2.0, 0, 0)),
    ("LeftForeArm", "LeftArm", (4.6, 0, 0)),
    ("LeftHand", "LeftForeArm", (3.8, 0, 0)),
    ("LeftFingerBase", "LeftHand", (0.5, 0, 0)),
    ("LeftHandIndex1", "LeftFingerBase", (0.7, 0, 0)),
    ("LThumb", "LeftHand", (0.3, 0, 0.4)),
    ("RightShoulder", "Spine1", (-0.4, 1.9, 0)),
    ("RightArm", "RightShoulder", (-2.0, 0, 0)),
    ("RightForeArm", "RightArm", (-4.6, 0, 0)),
    ("RightHand", "RightForeArm", (-3.8, 0, 0)),
    ("RightFingerBase", "RightHand", (-0.5, 0, 0)),
    ("RightHandIndex1", "RightFingerBase", (-0.7, 0, 0)),
    ("RThumb", "RightHand", (-0.3, 0, 0.4)),
]
END_SITES = {"LeftToeBase": (0, 0, 1.1), "RightToeBase": (0, 0, 1.1), "Head": (0, 1.8, 0),
             "LeftHandIndex1": (0.6, 0, 0), "LThumb": (0.4, 0, 0), "RightHandIndex1": (-0.6, 0, 0),
             "RThumb": (-0.4, 0, 0)}
FPS = 120
CYCLE = 1.1          # seconds for two strides


def pose(t):
    """Each joint's channels at t seconds: (Zrotation, Yrotation, Xrotation) in degrees; the root's position."""
    p = 2 * math.pi * t / CYCLE
    s, c = math.sin(p), math.cos(p)
    rot = {name: [0.0, 0.0, 0.0] for name, _, _ in JOINTS}
    # Legs: the thigh swings (a negative x turn takes the foot forward), the knee bends on the swing, the foot
    # keeps level.
    for side, sign, phase in (("Left", 1, 0.0), ("Right", -1, math.pi)):
        ps = math.sin(p + phase)
        swing = -28 * ps
        knee = 8 + 32 * max(0.0, math.sin(p + phase + 1.2)) ** 1.5
        rot[side + "UpLeg"] = [2 * sign * math.cos(p + phase), 0.0, swing]
        rot[side + "Leg"] = [0.0, 0.0, knee]
        rot[side + "Foot"] = [0.0, 0.0, -swing - knee + 6 * math.sin(p + phase + 0.6)]
        rot[side + "ToeBase"] = [0.0, 0.0, 10 * max(0.0, -math.sin(p + phase + 0.3))]
        # Arms down from the T-pose, swinging against the leg of their side; elbows a little bent.
        # (A z turn takes the arm down; a y turn takes the left arm back and the right arm forward.)
        rot[side + "Arm"] = [-sign * 72, sign * 22 * ps, 0.0]
        rot[side + "ForeArm"] = [0.0, -sign * (12 + 6 * ps), 0.0]
        rot[side + "Hand"] = [-sign * 8, 0.0, 0.0]
        rot[side + "Shoulder"] = [sign * 2 * s, 0.0, 0.0]
    rot["Hips"] = [2 * c, 6 * s, 3 + 2 * math.cos(2 * p)]
    rot["LowerBack"] = [0.0, -3 * s, -1.0]
    rot["Spine"] = [0.0, -2 * s, 0.0]
    rot["Spine1"] = [-1 * c, -2 * s, 1.0]
    rot["Neck"] = [0.0, 2 * s, -2.0]
    rot["Head"] = [0.0, 3 * s, 2 + 1.5 * math.cos(2 * p)]
    # Added to the OFFSET; the walk passes the origin half way through.
    position = (0.3 * math.sin(p), -0.35 + 0.35 * math.cos(2 * p), 16.0 * (t - CYCLE))
    return position, rot


def children(name):
    return [j for j in JOINTS if j[1] == name]


def write_joint(out, joint, depth):
    name, parent, offset = joint
    pad = "\t" * depth
    out.append(f"{pad}{'ROOT' if parent is None else 'JOINT'} {name}")
    out.append(pad + "{")
    out.append(pad + "\tOFFSET " + " ".join(f"{v:.6f}" for v in offset))
    if parent is None:
        out.append(pad + "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation")
    else:
        out.append(pad + "\tCHANNELS 3 Zrotation Yrotation Xrotation")
    for child in children(name):
        write_joint(out, child, depth + 1)
    if name in END_SITES:
        out.append(pad + "\tEnd Site")
        out.append(pad + "\t{")
        out.append(pad + "\t\tOFFSET " + " ".join(f"{v:.6f}" for v in END_SITES[name]))
        out.append(pad + "\t}")
    out.append(pad + "}")


def main():
    path = sys.argv[1]
    seconds = float(sys.argv[2]) if len(sys.argv) > 2 else 2 * CYCLE
    noise = float(sys.argv[3]) if len(sys.argv) > 3 else 0.0
    rng = random.Random(1)
    frames = int(round(seconds * FPS)) + 1
    out = ["HIERARCHY"]
    write_joint(out, JOINTS[0], 0)
    out += ["MOTION", f"Frames: {frames}", f"Frame Time: {1 / FPS:.8f}"]
    for f in range(frames):
        position, rot = pose(f / FPS)
        numbers = list(position) + rot["Hips"]
        for name, parent, _ in JOINTS[1:]:
            numbers += rot[name]
        if noise:
            numbers = [v + rng.gauss(0, noise * (0.01 if i < 3 else 1)) for i, v in enumerate(numbers)]
        out.append(" ".join(f"{v:.6f}" for v in numbers))
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
