#!/usr/bin/python3
"""A post-operative skull made from a plan's run, in another scanner's pose, as one binary STL.

  make_postop.py RUN_FOLDER OUT.stl
    the osteotomy's segment files (the moved ones where the plan put them), each moved segment off its
    plan by a known error. Prints {segment number: {"shift_mm": [x, y, z], "degrees": a}}: the shift of
    the segment's centre and the rotation about it, in the plan's frame.
  make_postop.py --device RUN_FOLDER SKULL.stl DEVICE.stl OUT.stl DEVICE_OUT.stl
    the skull with the device (an implant, a plate) off its plan by a known error; the device alone, as
    its segmentation by material would give it, in DEVICE_OUT.stl. Prints {"shift_mm": …, "degrees": …,
    "transform": the error as a row-major 4×4 in the plan's frame}.
"""
import json
import math
import os
import struct
import sys

import numpy as np



def read_stl(path):
    data = open(path, "rb").read()
    count = struct.unpack_from("<I", data, 80)[0]
    records = np.frombuffer(data, dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]), count=count, offset=84)
    return records["v"].astype(np.float64)


def rotation(axis, degrees):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    a = math.radians(degrees)
    return np.eye(3) + math.sin(a) * k + (1 - math.cos(a)) * k @ k


def write_stl(path, corners):
    with open(path, "wb") as stl:
        stl.write(b"postop".ljust(80, b" ") + struct.pack("<I", len(corners)))
        for triangle in corners.astype(np.float32):
            normal = np.cross(triangle[1] - triangle[0], triangle[2] - triangle[0])
            normal /= max(np.linalg.norm(normal), 1e-30)
            stl.write(struct.pack("<3f", *normal) + triangle.tobytes() + b"\0\0")


def off_plan(corners, shift, axis, degrees):
    centre = corners.reshape(-1, 3).mean(axis=0)
    return (corners - centre) @ rotation(axis, degrees).T + centre + np.array(shift)


errors = [([1.5, -2.0, 1.0], [1.0, 0.2, 0.1], 3.0), ([-1.0, 1.0, 0.5], [0.1, 0.3, 1.0], 4.5)]
scanner_rotation, scanner_shift = rotation([0.2, 1.0, 0.3], 6.0), np.array([15.0, -10.0, 30.0])


def in_scanner(corners):
    return corners @ scanner_rotation.T + scanner_shift


if sys.argv[1] == "--device":
    run, skull, device, out, device_out = sys.argv[2:7]
    shift, axis, degrees = [1.2, 1.5, -0.8], [0.3, 1.0, 0.2], 2.5
    planned = read_stl(os.path.join(run, device))
    moved = in_scanner(off_plan(planned, shift, axis, degrees))
    write_stl(out, np.concatenate([in_scanner(read_stl(os.path.join(run, skull))), moved]))
    write_stl(device_out, moved)
    centre, turn = planned.reshape(-1, 3).mean(axis=0), rotation(axis, degrees)
    error = np.eye(4)
    error[:3, :3], error[:3, 3] = turn, centre - turn @ centre + np.array(shift)
    print(json.dumps({"shift_mm": shift, "degrees": degrees, "transform": error.flatten().tolist()}))
    sys.exit(0)

run, out = sys.argv[1:3]
segments = json.load(open(os.path.join(run, "report.json")))["products"][0]["segments"]
triangles, truth = [], {}
for segment in segments:
    corners = read_stl(os.path.join(run, segment["file"]))
    if "moved" in segment:
        shift, axis, degrees = errors[len(truth)]
        corners = off_plan(corners, shift, axis, degrees)
        truth[segment["segment"]] = {"shift_mm": shift, "degrees": degrees}
    triangles.append(in_scanner(corners))
write_stl(out, np.concatenate(triangles))
print(json.dumps(truth))
