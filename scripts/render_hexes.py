#!/usr/bin/env python3
"""Renders a hex mesh (PREFIX.hex.vtk) cut away by a plane to a PNG, headless (run under
xvfb-run): the hexes whose centre lies on the kept side of the plane, their faces coloured
by the scaled Jacobian of their hex (VTK's vtkMeshQuality), edges drawn.

Usage: xvfb-run -a python3 scripts/render_hexes.py MESH.hex.vtk OUT.png [--cut X] [--axis 0|1|2]
       [--azimuth DEG] [--elevation DEG] [--sj-min X]
--cut is the fraction of the bounding box (along --axis) that is kept (default 0.6); colours
run from red at --sj-min (default 0.5) to green at 1.  Cells other than hexahedra (the
boundary quads and lines gmsh writes) are left out.
"""
import argparse

import vtk

from render_graph import save_png  # the same directory


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mesh")
    ap.add_argument("out")
    ap.add_argument("--cut", type=float, default=0.6)
    ap.add_argument("--axis", type=int, default=0)
    ap.add_argument("--azimuth", type=float, default=30)
    ap.add_argument("--elevation", type=float, default=25)
    ap.add_argument("--sj-min", type=float, default=0.5)
    a = ap.parse_args()

    reader = vtk.vtkUnstructuredGridReader()
    reader.SetFileName(a.mesh)
    reader.Update()
    grid = reader.GetOutput()
    quality = vtk.vtkMeshQuality()
    quality.SetInputData(grid)
    quality.SetHexQualityMeasureToScaledJacobian()
    quality.Update()
    q = quality.GetOutput()

    lo, hi = q.GetBounds()[2 * a.axis], q.GetBounds()[2 * a.axis + 1]
    limit = lo + a.cut * (hi - lo)
    ids = vtk.vtkIdTypeArray()
    for c in range(q.GetNumberOfCells()):
        if q.GetCellType(c) != vtk.VTK_HEXAHEDRON:
            continue
        pts = q.GetCell(c).GetPoints()
        centre = sum(pts.GetPoint(k)[a.axis] for k in range(pts.GetNumberOfPoints())) / pts.GetNumberOfPoints()
        if centre <= limit:
            ids.InsertNextValue(c)
    sel_node = vtk.vtkSelectionNode()
    sel_node.SetFieldType(vtk.vtkSelectionNode.CELL)
    sel_node.SetContentType(vtk.vtkSelectionNode.INDICES)
    sel_node.SetSelectionList(ids)
    sel = vtk.vtkSelection()
    sel.AddNode(sel_node)
    extract = vtk.vtkExtractSelection()
    extract.SetInputData(0, q)
    extract.SetInputData(1, sel)
    surface = vtk.vtkDataSetSurfaceFilter()
    surface.SetInputConnection(extract.GetOutputPort())
    surface.Update()

    lut = vtk.vtkLookupTable()
    lut.SetRange(a.sj_min, 1.0)
    lut.SetHueRange(0.0, 0.35)  # red (poor) to green (perfect)
    lut.Build()
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(surface.GetOutputPort())
    mapper.SetScalarModeToUseCellFieldData()
    mapper.SelectColorArray("Quality")
    mapper.SetLookupTable(lut)
    mapper.SetScalarRange(a.sj_min, 1.0)
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().EdgeVisibilityOn()
    actor.GetProperty().SetEdgeColor(0.1, 0.1, 0.1)
    actor.GetProperty().SetLineWidth(1.0)

    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(lut)
    bar.SetTitle("scaled Jacobian")
    bar.SetNumberOfLabels(3)
    bar.SetWidth(0.08)
    bar.SetHeight(0.5)

    ren = vtk.vtkRenderer()
    ren.SetBackground(1, 1, 1)
    ren.AddActor(actor)
    ren.AddActor2D(bar)
    bar.GetTitleTextProperty().SetColor(0, 0, 0)
    bar.GetLabelTextProperty().SetColor(0, 0, 0)
    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.AddRenderer(ren)
    win.SetSize(900, 700)
    ren.ResetCamera()
    cam = ren.GetActiveCamera()
    cam.Azimuth(a.azimuth)
    cam.Elevation(a.elevation)
    ren.ResetCameraClippingRange()
    cam.Zoom(1.0)
    save_png(win, a.out)


if __name__ == "__main__":
    main()
