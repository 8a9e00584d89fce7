#!/usr/bin/python3
"""Meshes a bone mask the way many hospitals' pipelines do, with VTK (Debian's python3-vtk9): marching
cubes of the mask, optionally Gaussian-smoothed first and decimated after. The implant bench and
tests use it as a mesher independent of Calvaria's own.

  vtk_mesh_mask.py MASK.mha OUT.stl [--smooth SIGMA_MM] [--decimate TRIANGLES]
"""
import argparse
import sys

from vtkmodules.vtkFiltersCore import vtkMarchingCubes, vtkQuadricDecimation, vtkTriangleFilter
from vtkmodules.vtkImagingCore import vtkImageCast, vtkImageConstantPad
from vtkmodules.vtkImagingGeneral import vtkImageGaussianSmooth
from vtkmodules.vtkIOImage import vtkMetaImageReader
from vtkmodules.vtkIOGeometry import vtkSTLWriter


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mask")
    parser.add_argument("out")
    parser.add_argument("--smooth", type=float, default=0.0, help="Gaussian sigma in mm before marching cubes")
    parser.add_argument("--decimate", type=int, default=0, help="decimate to about this many triangles")
    args = parser.parse_args()

    reader = vtkMetaImageReader()
    reader.SetFileName(args.mask)
    reader.Update()
    image = reader.GetOutput()
    if image.GetNumberOfPoints() == 0:
        sys.exit(f"{args.mask}: not a readable MetaImage")
    cast = vtkImageCast()
    cast.SetInputData(image)
    cast.SetOutputScalarTypeToFloat()
    # One layer of background around the mask, so bone at the edge of the scan is closed too.
    pad = vtkImageConstantPad()
    pad.SetInputConnection(cast.GetOutputPort())
    x0, x1, y0, y1, z0, z1 = image.GetExtent()
    pad.SetOutputWholeExtent(x0 - 1, x1 + 1, y0 - 1, y1 + 1, z0 - 1, z1 + 1)
    pad.SetConstant(0.0)
    last = pad
    if args.smooth > 0.0:
        smooth = vtkImageGaussianSmooth()
        smooth.SetInputConnection(pad.GetOutputPort())
        spacing = image.GetSpacing()
        smooth.SetStandardDeviations(*(args.smooth / s for s in spacing))
        smooth.SetRadiusFactors(3.0, 3.0, 3.0)
        last = smooth
    cubes = vtkMarchingCubes()
    cubes.SetInputConnection(last.GetOutputPort())
    cubes.SetValue(0, 0.5)
    cubes.ComputeNormalsOff()
    last = cubes
    if args.decimate > 0:
        cubes.Update()
        triangles = cubes.GetOutput().GetNumberOfPolys()
        if triangles > args.decimate:
            decimate = vtkQuadricDecimation()
            decimate.SetInputConnection(cubes.GetOutputPort())
            decimate.SetTargetReduction(1.0 - args.decimate / triangles)
            last = decimate
    clean = vtkTriangleFilter()
    clean.SetInputConnection(last.GetOutputPort())
    writer = vtkSTLWriter()
    writer.SetInputConnection(clean.GetOutputPort())
    writer.SetFileName(args.out)
    writer.SetFileTypeToBinary()
    if not writer.Write():
        sys.exit(f"{args.out}: could not be written")


if __name__ == "__main__":
    main()
