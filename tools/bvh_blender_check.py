# Checks walk-solve's BVH in Blender itself: imports the file with Blender's own importer
# at its defaults (File > Import > Motion Capture: Forward -Z, Up Y, scale 1), reads every
# joint's world position back frame by frame, and compares it with the timeline's CSV,
# mapped by the axes docs/exports.md states: Blender (x, y, z) = (x, -z, y) of ours.
#
#   blender -b --factory-startup --python tools/bvh_blender_check.py -- walk.bvh walk.csv
#
# Prints the largest difference per joint and exits 1 if any exceeds 1e-4 m.
import csv
import sys

import bpy

args = sys.argv[sys.argv.index("--") + 1:]
bvh_path, csv_path = args[0], args[1]
tolerance = 1e-4

with open(csv_path, newline="") as f:
    rows = list(csv.DictReader(f))


def ours(row, name, lateral):
    """A joint of the CSV in Blender's axes; `lateral` is its z when the CSV has only x, y."""
    z = float(row[name + "_z"]) if name + "_z" in row else lateral
    return (float(row[name + "_x"]), -z, float(row[name + "_y"]))


# Debian's Blender 3.4 runs Python 3.11, which dropped open()'s 'U' mode that the bundled
# BVH importer still asks for ("ValueError: invalid mode: 'rU'"): give the importer an
# open() without it. (Users of that Blender need the same one-line fix; docs/exports.md.)
import builtins  # noqa: E402

import io_anim_bvh.import_bvh as importer  # noqa: E402

importer.open = lambda path, mode="r", *a, **k: builtins.open(path, mode.replace("U", ""), *a, **k)

bpy.ops.import_anim.bvh(filepath=bvh_path, axis_forward="-Z", axis_up="Y", global_scale=1.0,
                        frame_start=1, use_fps_scale=False, rotate_mode="NATIVE")
armature = next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")
bones = armature.pose.bones
half_hip = abs(armature.data.bones["RightUpLeg"].head_local.y -
               armature.data.bones["Hips"].head_local.y)

# (bone, head or tail, CSV joint, its lateral z when the CSV is sagittal)
checks = [("Hips", "head", "hip", 0.0),
          ("RightLeg", "head", "knee_r", half_hip), ("RightLeg", "tail", "foot_r", half_hip),
          ("LeftLeg", "head", "knee_l", -half_hip), ("LeftLeg", "tail", "foot_l", -half_hip)]
optional = [("Neck", "head", "neck"), ("Neck", "tail", "head"),
            ("RightArm", "head", "shoulder_r"), ("RightForeArm", "head", "elbow_r"),
            ("RightForeArm", "tail", "hand_r"), ("LeftArm", "head", "shoulder_l"),
            ("LeftForeArm", "head", "elbow_l"), ("LeftForeArm", "tail", "hand_l")]
for bone, end, joint in optional:
    if bone in bones and joint + "_x" in rows[0]:
        checks.append((bone, end, joint, 0.0))
# A natural walk's feet: the foot bone from the ankle to the toe (the CSV is sagittal there).
for bone, joint, lateral in (("RightFoot", "toe_r", half_hip), ("LeftFoot", "toe_l", -half_hip)):
    if bone in bones and joint + "_x" in rows[0]:
        checks.append((bone, "tail", joint, lateral))

worst = {joint: 0.0 for _, _, joint, _ in checks}
for i, row in enumerate(rows):
    bpy.context.scene.frame_set(i + 1)
    for bone, end, joint, lateral in checks:
        p = armature.matrix_world @ getattr(bones[bone], end)
        q = ours(row, joint, lateral)
        worst[joint] = max(worst[joint], max(abs(p[k] - q[k]) for k in range(3)))

print(f"bvh_blender_check: {len(rows)} frames, Blender {bpy.app.version_string}")
for joint, error in worst.items():
    print(f"  {joint:12s} max |Blender - timeline| = {error:.2e} m")
failed = [j for j, e in worst.items() if e > tolerance]
if failed:
    print(f"FAILED: {', '.join(failed)} beyond {tolerance} m")
    sys.exit(1)
print(f"all joints within {tolerance} m")
