#!/usr/bin/env python3
"""Writes the small mesh and volume files of tests/data/good and tests/data/bad.

The files are committed; this script documents how each was made and regenerates them. Each bad file
has one line in bad/EXPECTED.tsv: the file, then a phrase its error message must contain.
"""
import gzip
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
GOOD = os.path.join(HERE, "good")
BAD = os.path.join(HERE, "bad")

# A unit cube (10 mm), outward-facing triangles.
CUBE_V = [(0, 0, 0), (10, 0, 0), (10, 10, 0), (0, 10, 0), (0, 0, 10), (10, 0, 10), (10, 10, 10), (0, 10, 10)]
CUBE_F = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4),
          (1, 2, 6), (1, 6, 5), (2, 3, 7), (2, 7, 6), (3, 0, 4), (3, 4, 7)]


def write(folder, name, data):
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(folder, name), mode) as f:
        f.write(data)


def binary_stl(tris, header=b"binary STL written by make_corpus.py", count=None):
    out = header.ljust(80, b" ")[:80] + struct.pack("<I", len(tris) if count is None else count)
    for t in tris:
        out += struct.pack("<3f", 0, 0, 0)
        for p in t:
            out += struct.pack("<3f", *p)
        out += b"\0\0"
    return out


def cube_tris():
    return [[CUBE_V[i] for i in f] for f in CUBE_F]


def ascii_stl(tris):
    lines = ["solid cube"]
    for t in tris:
        lines += ["  facet normal 0 0 0", "    outer loop"]
        lines += ["      vertex %s %s %s" % p for p in t]
        lines += ["    endloop", "  endfacet"]
    lines.append("endsolid cube")
    return "\n".join(lines) + "\n"


def ply(fmt, vertices, faces):
    header = "ply\nformat %s 1.0\ncomment cube\nelement vertex %d\nproperty float x\nproperty float y\n" \
             "property float z\nproperty uchar red\nelement face %d\nproperty list uchar int vertex_indices\n" \
             "end_header\n" % (fmt, len(vertices), len(faces))
    if fmt == "ascii":
        body = "".join("%s %s %s 200\n" % v for v in vertices) + "".join("3 %d %d %d\n" % f for f in faces)
        return (header + body).encode()
    e = ">" if fmt == "binary_big_endian" else "<"
    body = b"".join(struct.pack(e + "3fB", *v, 200) for v in vertices)
    body += b"".join(struct.pack(e + "B3i", 3, *f) for f in faces)
    return header.encode() + body


def main():
    os.makedirs(GOOD, exist_ok=True)
    os.makedirs(BAD, exist_ok=True)
    # Good files: every encoding of the same cube.
    write(GOOD, "cube_binary_solid_header.stl", binary_stl(cube_tris(), header=b"solid cube exported as binary"))
    write(GOOD, "cube_ascii.stl", ascii_stl(cube_tris()))
    write(GOOD, "cube_be.ply", ply("binary_big_endian", CUBE_V, CUBE_F))
    write(GOOD, "cube_le.ply", ply("binary_little_endian", CUBE_V, CUBE_F))
    write(GOOD, "cube_ascii.ply", ply("ascii", CUBE_V, CUBE_F))
    quads = [(1, 4, 3, 2), (5, 6, 7, 8), (1, 2, 6, 5), (2, 3, 7, 6), (3, 4, 8, 7), (4, 1, 5, 8)]
    obj = "# cube with quads, texture coordinates and normals\no cube\n"
    obj += "".join("v %s %s %s\n" % v for v in CUBE_V) + "vt 0 0\nvn 0 0 1\ns off\n"
    obj += "".join("f %d/1/1 %d/1/1 %d/1/1 %d/1/1\n" % q for q in quads[:3])
    obj += "".join("f %d//1 %d//1 %d//1 %d//1\n" % tuple(i - 9 for i in q) for q in quads[3:])  # negative indices
    write(GOOD, "cube_quads.obj", obj)

    expected = []

    def bad(name, data, phrase):
        write(BAD, name, data)
        expected.append((name, phrase))

    tris = cube_tris()
    bad("stl_truncated.stl", binary_stl(tris)[:84 + 50 * 5 + 17], "(truncated)")
    bad("stl_count_mismatch.stl", binary_stl(tris, count=3), "header says 3 triangles")
    bad("stl_too_short.stl", b"\x01" * 40, "needs at least 84 bytes")
    bad("stl_empty.stl", binary_stl([]), "contains no triangles")
    nan_tris = [list(t) for t in tris]
    nan_tris[4][1] = (float("nan"), 0.0, 0.0)
    bad("stl_nan.stl", binary_stl(nan_tris), "triangle 4 has a non-finite")
    bad("stl_solid_header_truncated.stl", binary_stl(tris, header=b"solid but binary")[:300], "(truncated)")
    bad("stl_ascii_inf.stl", ascii_stl(tris).replace("vertex 10 0 0", "vertex inf 0 0", 1), "not a finite number")
    bad("stl_ascii_truncated.stl", ascii_stl(tris)[:500], "line ")
    bad("obj_index_out_of_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "vertex index 4 is out of range")
    bad("obj_nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "line 2: a vertex coordinate is not a finite number")
    bad("obj_no_faces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "contains no triangles")
    bad("obj_bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", "expected a vertex index")
    bad("obj_missing_coordinate.obj", "v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n", "line 2: expected a vertex coordinate")
    bad("ply_truncated.ply", ply("binary_little_endian", CUBE_V, CUBE_F)[:-30], "truncated at byte")
    bad("ply_index_out_of_range.ply", ply("ascii", CUBE_V, CUBE_F[:-1] + [(3, 4, 99)]), "vertex index 99, out of range")
    bad("ply_nan.ply", ply("ascii", [(float("nan"), 0, 0)] + CUBE_V[1:], CUBE_F), "not a finite number")
    bad("ply_no_end_header.ply", b"ply\nformat ascii 1.0\nelement vertex 3\n", "no 'end_header'")
    bad("ply_no_faces.ply", ply("ascii", CUBE_V, []), "contains no triangles")

    # Volumes: a 4 x 3 x 2 uint8 mask.
    voxels = bytes(range(24))
    nrrd_header = "NRRD0004\ntype: uint8\ndimension: 3\nspace: left-posterior-superior\nsizes: 4 3 2\n" \
                  "space directions: (1,0,0) (0,1,0) (0,0,2)\nkinds: domain domain domain\nencoding: %s\n" \
                  "space origin: (0,0,0)\n\n"
    write(GOOD, "mask_raw.nrrd", (nrrd_header % "raw").encode() + voxels)
    write(GOOD, "mask_gzip.nrrd", (nrrd_header % "gzip").encode() + gzip.compress(voxels, mtime=0))
    ras = (nrrd_header % "raw").replace("left-posterior-superior", "right-anterior-superior")
    write(GOOD, "mask_ras.nrrd", ras.replace("space origin: (0,0,0)", "space origin: (10,20,30)").encode() + voxels)
    bad("nrrd_gzip_truncated.nrrd", (nrrd_header % "gzip").encode() + gzip.compress(voxels, mtime=0)[:20],
        "cannot read NRRD: expected 24 bytes but received")
    bad("nrrd_raw_short.nrrd", (nrrd_header % "raw").encode() + voxels[:10], "cannot read NRRD: fread got only 10")
    bad("nrrd_2d.nrrd", b"NRRD0004\ntype: uint8\ndimension: 2\nsizes: 4 3\nencoding: raw\n\n" + voxels[:12],
        "expected a 3D volume")
    mhd = "ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementSpacing = 1 1 2\nElementType = %s\n" \
          "ElementDataFile = %s\n"
    write(GOOD, "mask.mhd", mhd % ("MET_UCHAR", "mask.raw"))
    write(GOOD, "mask.raw", voxels)
    bad("mhd_missing_data.mhd", mhd % ("MET_UCHAR", "nowhere.raw"), "nowhere.raw: cannot open")
    bad("mhd_truncated.mhd", mhd % ("MET_UCHAR", "mhd_truncated.raw"), "truncated: expected 24 bytes")
    write(BAD, "mhd_truncated.raw", voxels[:20])
    floats = [0.0] * 24
    floats[7] = float("nan")
    bad("mhd_nan.mhd", mhd % ("MET_FLOAT", "mhd_nan.raw"), "voxel 7 is NaN or infinite")
    write(BAD, "mhd_nan.raw", struct.pack("<24f", *floats))
    bad("mhd_no_dimsize.mhd", "ObjectType = Image\nNDims = 3\nElementType = MET_UCHAR\nElementDataFile = mask.raw\n",
        "has no DimSize")

    # Plans.
    plan = '{"calvaria_plan": %s, "id": "p", "date": "2026-12-13", "inputs": [%s], "products": [%s]%s}\n'
    cube_input = '{"id": "cube", "kind": "mesh", "path": "../good/cube_ascii.stl"}'
    bad("plan_newer_version.json", plan % ("2", cube_input, "", ""), "newer than the version 1")
    bad("plan_unknown_field.json", plan % ("1", cube_input, "", ', "colour": "blue"'), "colour: unknown field")
    bad("plan_wrong_type.json", plan % ("1", cube_input.replace('"mesh"', "3"), "", ""),
        "inputs[0].kind: expected a string, found a number")
    bad("plan_not_json.json", '{"calvaria_plan": 1, "id": ', "not valid JSON")
    bad("plan_nan_point.json", plan % ("1", cube_input, "", ', "entities": [{"type": "reference_point", "id": "a", '
                                       '"name": "A", "position": [NaN, 0, 0]}]'), "not valid JSON")
    bad("plan_dangling_input.json", plan % ("1", cube_input, '{"type": "clean_mesh", "id": "c", "input": "skull"}', ""),
        "products[0].input: names no input of this plan")
    bad("plan_not_a_plan.json", '{"id": "p"}\n', "not a Calvaria plan")

    with open(os.path.join(BAD, "EXPECTED.tsv"), "w") as f:
        f.write("# file\tphrase its one-line error must contain (the file name is always in the message too)\n")
        for name, phrase in expected:
            f.write("%s\t%s\n" % (name, phrase))


if __name__ == "__main__":
    main()
