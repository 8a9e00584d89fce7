#!/usr/bin/python3
"""A post-operative skull made from a plan's run: its segment files (the moved ones where the plan put
them) with each moved segment off its plan by a known error, the whole in another scanner's pose, as
one binary STL. Prints the errors as JSON: {segment file: {"shift_mm": [x, y, z], "degrees": a}}, the
shift of the segment's centre and the rotation about it, in the plan's frame.

usage: make_postop.py RUN_FOLDER OUT.stl
"""
import json
import math
import os
import struct
import sys

import numpy as np

run, out = sys.argv[1:3]
report = json.load(open(os.path.join(run, "report.json")))
segments = report["products"][0]["segments"]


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


errors = [([1.5, -2.0, 1.0], [1.0, 0.2, 0.1], 3.0), ([-1.0, 1.0, 0.5], [0.1, 0.3, 1.0], 4.5)]
scanner_rotation, scanner_shift = rotation([0.2, 1.0, 0.3], 6.0), np.array([15.0, -10.0, 30.0])
triangles, truth = [], {}
for segment in segments:
    corners = read_stl(os.path.join(run, segment["file"]))
    if "moved" in segment:
        shift, axis, degrees = errors[len(truth)]
        centre = corners.reshape(-1, 3).mean(axis=0)
        corners = (corners - centre) @ rotation(axis, degrees).T + centre + np.array(shift)
        truth[segment["segment"]] = {"shift_mm": shift, "degrees": degrees}
    triangles.append(corners @ scanner_rotation.T + scanner_shift)
corners = np.concatenate(triangles)
with open(out, "wb") as stl:
    stl.write(b"postop".ljust(80, b" ") + struct.pack("<I", len(corners)))
    for triangle in corners.astype(np.float32):
        normal = np.cross(triangle[1] - triangle[0], triangle[2] - triangle[0])
        normal /= max(np.linalg.norm(normal), 1e-30)
        stl.write(struct.pack("<3f", *normal) + triangle.tobytes() + b"\0\0")
print(json.dumps(truth))
