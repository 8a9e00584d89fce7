#!/usr/bin/python3
"""A closed mesh voxelised by VTK into a 0/1 MetaImage mask, as a segmentation would give it: another
tool's voxels, meshed again by the program under test.

usage: voxelise.py MESH.stl OUT.mhd SPACING_MM
"""
import sys

import vtk

source, out, spacing = sys.argv[1], sys.argv[2], float(sys.argv[3])
reader = vtk.vtkSTLReader()
reader.SetFileName(source)
reader.Update()
mesh = reader.GetOutput()
bounds = mesh.GetBounds()
margin = 3.0  # mm of background round the mesh, so that its surface closes
origin = [bounds[0] - margin, bounds[2] - margin, bounds[4] - margin]
size = [int((bounds[2 * i + 1] - bounds[2 * i] + 2 * margin) / spacing) + 1 for i in range(3)]

image = vtk.vtkImageData()
image.SetSpacing(spacing, spacing, spacing)
image.SetOrigin(origin)
image.SetDimensions(size)
image.AllocateScalars(vtk.VTK_UNSIGNED_CHAR, 1)
image.GetPointData().GetScalars().Fill(1)
stencil = vtk.vtkPolyDataToImageStencil()
stencil.SetInputData(mesh)
stencil.SetOutputOrigin(origin)
stencil.SetOutputSpacing(image.GetSpacing())
stencil.SetOutputWholeExtent(image.GetExtent())
inside = vtk.vtkImageStencil()
inside.SetInputData(image)
inside.SetStencilConnection(stencil.GetOutputPort())
inside.ReverseStencilOff()
inside.SetBackgroundValue(0)
inside.Update()
writer = vtk.vtkMetaImageWriter()
writer.SetFileName(out)
writer.SetCompression(False)
writer.SetInputData(inside.GetOutput())
writer.Write()
