#!/usr/bin/python3
"""Asserts that `calvaria postop` found a device's known error back: every vertex of the planned device
moved by the reported planned-to-achieved motion lies within TOLERANCE_MM of where the error put it,
and the rotation between them is under DEGREES.

usage: check_postop_device.py REPORT.json TRUTH.json DEVICE_ID PLANNED.stl TOLERANCE_MM DEGREES
"""
import json
import math
import struct
import sys

import numpy as np

report_file, truth_file, device_id, planned_file = sys.argv[1:5]
tolerance, degrees = float(sys.argv[5]), float(sys.argv[6])
report, truth = json.load(open(report_file)), json.load(open(truth_file))
device = next(d for d in report["devices"] if d["id"] == device_id)
assert device["planned_to_achieved"], f"{device_id}: no pose found"
found = np.array(device["planned_to_achieved"]["transform"]).reshape(4, 4)
expected = np.array(truth["transform"]).reshape(4, 4)

data = open(planned_file, "rb").read()
count = struct.unpack_from("<I", data, 80)[0]
corners = np.frombuffer(data, dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]), count=count, offset=84)["v"]
points = corners.reshape(-1, 3).astype(np.float64)
worst = np.linalg.norm(points @ (found[:3, :3] - expected[:3, :3]).T + (found[:3, 3] - expected[:3, 3]), axis=1).max()
difference = found[:3, :3] @ expected[:3, :3].T
angle = math.degrees(math.acos(max(-1.0, min(1.0, (np.trace(difference) - 1) / 2))))
print(f"{device_id}: found within {worst:.3f} mm and {angle:.3f}° of its error ({truth['shift_mm']} mm, {truth['degrees']}°)")
assert worst < tolerance and angle < degrees, (worst, angle)
assert device["measured_against"] == "its own surface", device
