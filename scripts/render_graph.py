#!/usr/bin/env python3
"""Renders a singularity graph (PREFIX.singularities.vtk) inside the boundary of its tet
mesh (PREFIX.tets.mesh) to a PNG, headless (run under xvfb-run).

Usage: xvfb-run -a python3 scripts/render_graph.py PREFIX OUT.png [--stage 0|1] [--azimuth DEG]

Colours: interior edges of valence 3 red, valence 5 blue, other interior types (valence
2/6, compound) yellow; surface sharp edges grey; inadmissible surface edges magenta;
singular boundary vertices green (+1) / cyan (-1).
"""
import argparse

import vtk


def read_medit_boundary(path):
    """The Triangles section of a Medit .mesh file as vtkPolyData."""
    tokens = open(path).read().split()
    pts, tris, i = vtk.vtkPoints(), vtk.vtkCellArray(), 0
    while i < len(tokens):
        t = tokens[i]
        if t == "Vertices":
            n = int(tokens[i + 1]); i += 2
            for _ in range(n):
                pts.InsertNextPoint(float(tokens[i]), float(tokens[i + 1]), float(tokens[i + 2])); i += 4
        elif t == "Triangles":
            n = int(tokens[i + 1]); i += 2
            for _ in range(n):
                tris.InsertNextCell(3)
                for k in range(3):
                    tris.InsertCellPoint(int(tokens[i + k]) - 1)
                i += 4
        elif t in ("Tetrahedra",):
            n = int(tokens[i + 1]); i += 2 + 5 * n
        elif t in ("Edges",):
            n = int(tokens[i + 1]); i += 2 + 3 * n
        elif t in ("Corners",):
            n = int(tokens[i + 1]); i += 2 + n
        else:
            i += 1
    poly = vtk.vtkPolyData()
    poly.SetPoints(pts)
    poly.SetPolys(tris)
    return poly


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("prefix")
    ap.add_argument("out")
    ap.add_argument("--stage", type=int, default=None)
    ap.add_argument("--azimuth", type=float, default=35.0)
    ap.add_argument("--elevation", type=float, default=25.0)
    ap.add_argument("--size", type=int, default=900)
    ap.add_argument("--zoom", type=float, default=1.0)
    a = ap.parse_args()

    surface = read_medit_boundary(a.prefix + ".tets.mesh")
    reader = vtk.vtkUnstructuredGridReader()
    reader.SetFileName(a.prefix + ".singularities.vtk")
    reader.ReadAllScalarsOn()  # every cell-data array, not only the first
    reader.Update()
    graph = reader.GetOutput()
    cd = graph.GetCellData()

    def value(name, c):
        arr = cd.GetArray(name)
        return arr.GetValue(c) if arr else 0

    lines = vtk.vtkCellArray()
    verts = vtk.vtkCellArray()
    colors = vtk.vtkUnsignedCharArray()
    colors.SetNumberOfComponents(3)
    vcolors = vtk.vtkUnsignedCharArray()
    vcolors.SetNumberOfComponents(3)
    for c in range(graph.GetNumberOfCells()):
        if a.stage is not None and value("stage", c) != a.stage:
            continue
        cell = graph.GetCell(c)
        ids = [cell.GetPointId(k) for k in range(cell.GetNumberOfPoints())]
        if cell.GetCellType() == vtk.VTK_LINE:
            lines.InsertNextCell(2)
            lines.InsertCellPoint(ids[0])
            lines.InsertCellPoint(ids[1])
            if value("surface", c):
                colors.InsertNextTuple3(*((110, 110, 110) if value("admissible", c) else (230, 0, 230)))
            else:
                v = value("valence", c)
                colors.InsertNextTuple3(*((220, 30, 30) if v == 3 else (30, 60, 230) if v == 5 else (240, 200, 0)))
        elif cell.GetCellType() == vtk.VTK_VERTEX:
            verts.InsertNextCell(1)
            verts.InsertCellPoint(ids[0])
            q = value("defect_quarter_turns", c)
            vcolors.InsertNextTuple3(*((0, 180, 0) if q == 1 else (0, 200, 200) if q == -1 else (230, 0, 230)))

    bounds = surface.GetBounds()
    diag = ((bounds[1] - bounds[0]) ** 2 + (bounds[3] - bounds[2]) ** 2 + (bounds[5] - bounds[4]) ** 2) ** 0.5

    line_poly = vtk.vtkPolyData()
    line_poly.SetPoints(graph.GetPoints())
    line_poly.SetLines(lines)
    line_poly.GetCellData().SetScalars(colors)
    tubes = vtk.vtkTubeFilter()
    tubes.SetInputData(line_poly)
    tubes.SetRadius(diag * 0.0025)
    tubes.SetNumberOfSides(8)
    line_mapper = vtk.vtkPolyDataMapper()
    line_mapper.SetInputConnection(tubes.GetOutputPort())
    line_mapper.SetScalarModeToUseCellData()
    line_actor = vtk.vtkActor()
    line_actor.SetMapper(line_mapper)

    vert_poly = vtk.vtkPolyData()
    vert_poly.SetPoints(graph.GetPoints())
    vert_poly.SetVerts(verts)
    vert_poly.GetCellData().SetScalars(vcolors)
    glyph_src = vtk.vtkSphereSource()
    glyph_src.SetRadius(diag * 0.008)
    to_points = vtk.vtkCellCenters()
    to_points.SetInputData(vert_poly)
    to_points.VertexCellsOn()
    to_points.CopyArraysOn()
    glyphs = vtk.vtkGlyph3D()
    glyphs.SetInputConnection(to_points.GetOutputPort())
    glyphs.SetSourceConnection(glyph_src.GetOutputPort())
    glyphs.SetColorModeToColorByScalar()
    glyphs.ScalingOff()
    vert_mapper = vtk.vtkPolyDataMapper()
    vert_mapper.SetInputConnection(glyphs.GetOutputPort())
    vert_actor = vtk.vtkActor()
    vert_actor.SetMapper(vert_mapper)

    surf_mapper = vtk.vtkPolyDataMapper()
    surf_mapper.SetInputData(surface)
    surf_actor = vtk.vtkActor()
    surf_actor.SetMapper(surf_mapper)
    surf_actor.GetProperty().SetColor(0.75, 0.8, 0.9)
    surf_actor.GetProperty().SetOpacity(0.18)

    ren = vtk.vtkRenderer()
    ren.SetBackground(1, 1, 1)
    for actor in (surf_actor, line_actor, vert_actor):
        ren.AddActor(actor)
    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(a.size, a.size)
    win.AddRenderer(ren)
    ren.ResetCamera()
    cam = ren.GetActiveCamera()
    cam.Azimuth(a.azimuth)
    cam.Elevation(a.elevation)
    cam.OrthogonalizeViewUp()
    ren.ResetCamera()
    cam.Zoom(a.zoom)
    save_png(win, a.out)


def save_png(win, path):
    """renders `win` and writes it to `path` (also used by render_hexes.py)"""
    win.Render()
    shot = vtk.vtkWindowToImageFilter()
    shot.SetInput(win)
    shot.Update()
    png = vtk.vtkPNGWriter()
    png.SetFileName(path)
    png.SetInputConnection(shot.GetOutputPort())
    png.Write()


if __name__ == "__main__":
    main()
