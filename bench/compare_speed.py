#!/usr/bin/python3
"""How fast `calvaria compare` is against Open3D on the issue's case: 1,000,000 points against a
1,000,000-triangle mesh (the bundled skull subdivided and decimated), on the same cores in one run.

usage: bench/compare_speed.py CALVARIA ASSETS WORKDIR [--cores 0,1]
Prints, for each: the time to build the index and align to convergence, the time to measure the
deviations of every point, and Open3D's over calvaria's as a ratio. Open3D aligns and measures onto
1,000,000 points sampled on B with their triangles' normals (its closest points on triangles stop on
an assertion of Debian's build at this size).
"""
import argparse
import json
import math
import os
import subprocess
import time

import numpy as np
import open3d as o3d

parser = argparse.ArgumentParser()
parser.add_argument("calvaria")
parser.add_argument("assets")
parser.add_argument("work")
parser.add_argument("--cores", default="0,1", help="CPU list both run on (taskset), default 0,1: two cores as CI")
arguments = parser.parse_args()
os.makedirs(arguments.work, exist_ok=True)
cores = {int(c) for c in arguments.cores.split(",")}
os.sched_setaffinity(0, cores)  # Open3D here; calvaria inherits it

mesh = o3d.io.read_triangle_mesh(os.path.join(arguments.assets, "meshes", "skull.obj"))
mesh = mesh.subdivide_midpoint(number_of_iterations=2).simplify_quadric_decimation(1_000_000)
mesh.compute_vertex_normals()
b_path = os.path.join(arguments.work, "skull_1m.ply")
o3d.io.write_triangle_mesh(b_path, mesh)

rng = np.random.default_rng(1)
cloud = mesh.sample_points_uniformly(number_of_points=1_000_000)
points = np.asarray(cloud.points) + rng.normal(0.0, 0.05, (1_000_000, 3))
axis = np.array([0.3, 0.5, 0.8]) / np.linalg.norm([0.3, 0.5, 0.8])
k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
angle = math.radians(1.0)
R = np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k
centre = points.mean(axis=0)
points = (points - centre) @ R.T + centre + np.array([0.8, -0.5, 0.4])
a_path = os.path.join(arguments.work, "scan_1m.ply")
o3d.io.write_point_cloud(a_path, o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points)))
print(f"B: {len(mesh.triangles)} triangles; A: {len(points)} points; cores {sorted(cores)}")


def calvaria(label, *options):
    out = os.path.join(arguments.work, label)
    subprocess.run([arguments.calvaria, "compare", a_path, b_path, "--out", out, "--no-pictures", *options], check=True,
                   stdout=subprocess.DEVNULL)
    report = json.load(open(os.path.join(out, "report.json")))
    return report["seconds"], report["alignment"]["iterations"], report["points"]["compared"]


ours_all, iterations_all, _ = calvaria("all_points", "--thin", "0", "--trim", "1", "--icp-points", "1000000")
ours_default, iterations_default, compared_default = calvaria("defaults")

start = time.perf_counter()
source = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
target = mesh.sample_points_uniformly(number_of_points=1_000_000, use_triangle_normal=True)
icp = o3d.pipelines.registration.registration_icp(
    source, target, 5.0, np.eye(4), o3d.pipelines.registration.TransformationEstimationPointToPlane(),
    o3d.pipelines.registration.ICPConvergenceCriteria(max_iteration=100))
theirs_icp = time.perf_counter() - start
# Open3D's closest points on triangles (RaycastingScene.compute_distance) stop on an assertion of
# Debian's build at this size, so its deviations are to the nearest of B's 1 M surface samples.
start = time.perf_counter()
source.transform(icp.transformation)
distances = np.asarray(source.compute_point_cloud_distance(target))
theirs_distance = time.perf_counter() - start

print(f"{'':38s} {'index + ICP':>12s} {'deviations':>11s}")
print(f"{'calvaria, every point, untrimmed':38s} {ours_all['index_and_alignment']:10.2f} s {ours_all['deviations']:9.2f} s   ({iterations_all} iterations)")
print(f"{'calvaria, defaults (0.4 mm grid, 100k)':38s} {ours_default['index_and_alignment']:10.2f} s {ours_default['deviations']:9.2f} s   "
      f"({iterations_default} iterations, {compared_default} points after thinning)")
print(f"{'Open3D (onto 1M samples of B)':38s} {theirs_icp:10.2f} s {theirs_distance:9.2f} s   (fitness {icp.fitness:.3f})")
print(f"Open3D / calvaria, every point: ICP {theirs_icp / ours_all['index_and_alignment']:.2f}, "
      f"deviations {theirs_distance / ours_all['deviations']:.2f}")
