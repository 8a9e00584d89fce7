#!/usr/bin/python3
"""`calvaria compare` checked against Open3D (Debian's python3-open3d), a library nobody here wrote.

Pairs made from the bundled skull (100,000 triangles): the skull moved by a small known motion with
scanner noise, the vault alone (a partial scan), and a skull with a bump. For each, calvaria's
point-to-plane ICP and Open3D's (registration_icp, point-to-plane, onto B's surface sampled densely)
must agree within 0.05 mm (the largest difference in where they put A's points) and 0.05 degrees, and
the mean deviations Open3D measures (RaycastingScene, closest points on B's triangles) for A moved by
calvaria's transform must match calvaria's within 0.01 mm, signed and unsigned.

usage: open3d_check.py CALVARIA ASSETS WORKDIR
"""
import json
import math
import os
import subprocess
import sys

import numpy as np
import open3d as o3d

calvaria, assets, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
skull = o3d.io.read_triangle_mesh(os.path.join(assets, "meshes", "skull.obj"))
V = np.asarray(skull.vertices)
F = np.asarray(skull.triangles)
skull.compute_vertex_normals()
skull.compute_triangle_normals()
triangle_normals = np.asarray(skull.triangle_normals)
N = np.asarray(skull.vertex_normals)
rng = np.random.default_rng(20261222)


def rotation(axis, degrees):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    a = math.radians(degrees)
    return np.eye(3) + math.sin(a) * k + (1 - math.cos(a)) * k @ k


def write_xyz(path, points):
    np.savetxt(path, points, fmt="%.6f")


def moved(points, R, t):
    return points @ R.T + t


centre = V.mean(axis=0)
R0 = rotation([0.3, 0.5, 0.8], 2.5)
t0 = centre - R0 @ centre + np.array([1.5, -1.0, 0.8])
cases = {}
# 1. the whole skull's vertices moved, with 0.05 mm of scanner noise
cases["moved"] = moved(V, R0, t0) + rng.normal(0.0, 0.05, V.shape)
# 2. the vault only: a partial scan
vault = V[V[:, 2] > np.median(V[:, 2])]
cases["vault"] = moved(vault, rotation([1, -0.2, 0.1], 1.5), np.array([-0.7, 0.4, 1.2]) + centre - rotation([1, -0.2, 0.1], 1.5) @ centre)
# 3. a 1.2 mm bump on the vertex, then moved
top = V[np.argmax(V[:, 2])]
bump = V + N * (1.2 * np.exp(-(np.linalg.norm(V - top, axis=1) / 20.0) ** 2))[:, None]
cases["bump"] = moved(bump, R0, t0)

target = skull.sample_points_uniformly(number_of_points=1_500_000, use_triangle_normal=True)
scene = o3d.t.geometry.RaycastingScene()
scene.add_triangles(o3d.t.geometry.TriangleMesh.from_legacy(skull))
b_path = os.path.join(assets, "meshes", "skull.obj")

failures = []
for name, points in cases.items():
    a_path = os.path.join(work, name + ".xyz")
    write_xyz(a_path, points)
    out = os.path.join(work, name)
    subprocess.run([calvaria, "compare", a_path, b_path, "--out", out, "--thin", "0", "--trim", "1", "--no-pictures",
                    "--icp-points", str(len(points))], check=True, stdout=subprocess.DEVNULL)
    report = json.load(open(os.path.join(out, "report.json")))
    ours = np.array(report["alignment"]["transform"]).reshape(4, 4)

    source = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
    icp = o3d.pipelines.registration.registration_icp(
        source, target, 10.0, np.eye(4), o3d.pipelines.registration.TransformationEstimationPointToPlane(),
        o3d.pipelines.registration.ICPConvergenceCriteria(relative_fitness=1e-9, relative_rmse=1e-9, max_iteration=200))
    theirs = icp.transformation
    difference_mm = np.linalg.norm(moved(points, ours[:3, :3], ours[:3, 3]) - moved(points, theirs[:3, :3], theirs[:3, 3]), axis=1).max()
    cosine = (np.trace(ours[:3, :3] @ theirs[:3, :3].T) - 1.0) / 2.0
    difference_degrees = math.degrees(math.acos(max(-1.0, min(1.0, cosine))))

    on_b = o3d.core.Tensor(moved(points, ours[:3, :3], ours[:3, 3]).astype(np.float32))
    unsigned = scene.compute_distance(on_b).numpy()
    # The side from Open3D's closest point and its triangle's normal (its compute_signed_distance
    # counts ray crossings, which this Debian build gets wrong on the skull: everything outside).
    closest = scene.compute_closest_points(on_b)
    faces = closest["primitive_ids"].numpy()
    side = np.einsum("ij,ij->i", on_b.numpy() - closest["points"].numpy(), triangle_normals[faces])
    signed = np.where(side < 0.0, -unsigned, unsigned)
    ours_signed, ours_unsigned = report["deviation"]["signed"]["mean"], report["deviation"]["unsigned"]["mean"]
    print(f"{name:6s} ICP: calvaria and Open3D place A within {difference_mm:.4f} mm and {difference_degrees:.4f} degrees; "
          f"mean deviation unsigned {ours_unsigned:.4f} vs {unsigned.mean():.4f} mm, signed {ours_signed:.4f} vs {signed.mean():.4f} mm")
    if difference_mm > 0.05 or difference_degrees > 0.05:
        failures.append(f"{name}: the alignments differ by {difference_mm:.4f} mm, {difference_degrees:.4f} degrees")
    if abs(unsigned.mean() - ours_unsigned) > 0.01 or abs(signed.mean() - ours_signed) > 0.01:
        failures.append(f"{name}: the mean deviations differ: unsigned {ours_unsigned} vs {unsigned.mean():.4f}, signed {ours_signed} vs {signed.mean():.4f}")

if failures:
    print("\n".join(failures), file=sys.stderr)
    sys.exit(1)
print("calvaria compare agrees with Open3D on", len(cases), "pairs")
