#!/usr/bin/python3
"""Renders a cut hex mesh to a PNG: its boundary coloured by the scaled Jacobian of each hex
(cell array hexcut_sj, red 0 to blue 1), mesh edges drawn thin, and the new boundary (faces
whose nodes all lie on the tool, point array hexcut_entity > 0) outlined in black.

usage: scripts/render.py MESH.vtk|MESH.vtu OUT.png [--size W H] [--azimuth DEG] [--elevation DEG]

Uses Debian's VTK (python3-vtk9). Without a display it runs itself again under xvfb-run
(Debian package xvfb) when that is installed, else it says so and exits 2.
"""
import argparse
import os
import shutil
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("mesh")
    ap.add_argument("png")
    ap.add_argument("--size", type=int, nargs=2, default=[640, 500])
    ap.add_argument("--azimuth", type=float, default=35.0)
    ap.add_argument("--elevation", type=float, default=30.0)
    a = ap.parse_args()
    if not os.environ.get("DISPLAY") and not os.environ.get("HEXCUT_RENDER_UNDER_XVFB"):
        xvfb = shutil.which("xvfb-run")
        if not xvfb:
            print("render.py: no display and no xvfb-run (apt-get install xvfb)", file=sys.stderr)
            return 2
        env = dict(os.environ, HEXCUT_RENDER_UNDER_XVFB="1")
        return subprocess.call([xvfb, "-a", sys.executable, os.path.abspath(__file__)] + sys.argv[1:], env=env)
    try:
        import vtk
    except ImportError:
        print("render.py: python3-vtk9 is not installed", file=sys.stderr)
        return 2
    if not os.path.isfile(a.mesh):
        print("render.py: %s: no such file" % a.mesh, file=sys.stderr)
        return 2
    reader = vtk.vtkXMLUnstructuredGridReader() if a.mesh.lower().endswith(".vtu") else vtk.vtkUnstructuredGridReader()
    reader.SetFileName(a.mesh)
    if hasattr(reader, "ReadAllScalarsOn"):
        reader.ReadAllScalarsOn()
        reader.ReadAllFieldsOn()
    reader.Update()
    grid = reader.GetOutput()
    if grid.GetNumberOfCells() == 0:
        print("render.py: %s: no cells" % a.mesh, file=sys.stderr)
        return 2
    surf = vtk.vtkDataSetSurfaceFilter()
    surf.SetInputData(grid)
    surf.Update()
    poly = surf.GetOutput()

    lut = vtk.vtkLookupTable()
    lut.SetHueRange(0.0, 0.667)  # red (0) to blue (1)
    lut.SetTableRange(0.0, 1.0)
    lut.Build()
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(poly)
    if poly.GetCellData().GetArray("hexcut_sj") is not None:
        mapper.SetScalarModeToUseCellFieldData()
        mapper.SelectColorArray("hexcut_sj")
        mapper.SetLookupTable(lut)
        mapper.SetScalarRange(0.0, 1.0)
        mapper.ScalarVisibilityOn()
    else:
        mapper.ScalarVisibilityOff()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().EdgeVisibilityOn()
    actor.GetProperty().SetEdgeColor(0.25, 0.25, 0.25)
    actor.GetProperty().SetLineWidth(0.5)

    ren = vtk.vtkRenderer()
    ren.SetBackground(1, 1, 1)
    ren.AddActor(actor)

    # the new boundary: boundary quads whose four nodes are on the tool, and their rim
    ent = poly.GetPointData().GetArray("hexcut_entity")
    if ent is not None:
        ids = vtk.vtkIdTypeArray()
        for c in range(poly.GetNumberOfCells()):
            pts = poly.GetCell(c).GetPointIds()
            if all(ent.GetValue(pts.GetId(k)) > 0 for k in range(pts.GetNumberOfIds())):
                ids.InsertNextValue(c)
        if ids.GetNumberOfTuples() > 0:
            node = vtk.vtkSelectionNode()
            node.SetFieldType(vtk.vtkSelectionNode.CELL)
            node.SetContentType(vtk.vtkSelectionNode.INDICES)
            node.SetSelectionList(ids)
            sel = vtk.vtkSelection()
            sel.AddNode(node)
            ex = vtk.vtkExtractSelection()
            ex.SetInputData(0, poly)
            ex.SetInputData(1, sel)
            geo = vtk.vtkGeometryFilter()
            geo.SetInputConnection(ex.GetOutputPort())
            rim = vtk.vtkFeatureEdges()
            rim.SetInputConnection(geo.GetOutputPort())
            rim.BoundaryEdgesOn()
            rim.FeatureEdgesOn()
            rim.SetFeatureAngle(30.0)
            rim.NonManifoldEdgesOff()
            rim.ManifoldEdgesOff()
            rim.ColoringOff()
            rm = vtk.vtkPolyDataMapper()
            rm.SetInputConnection(rim.GetOutputPort())
            rm.ScalarVisibilityOff()
            ra = vtk.vtkActor()
            ra.SetMapper(rm)
            ra.GetProperty().SetColor(0, 0, 0)
            ra.GetProperty().SetLineWidth(3.0)
            ren.AddActor(ra)

    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(lut)
    bar.SetTitle("scaled Jacobian")
    bar.SetNumberOfLabels(6)
    bar.GetTitleTextProperty().SetColor(0, 0, 0)
    bar.GetLabelTextProperty().SetColor(0, 0, 0)
    bar.SetWidth(0.1)
    bar.SetHeight(0.5)
    bar.SetPosition(0.86, 0.1)
    ren.AddActor2D(bar)

    cam = ren.GetActiveCamera()
    ren.ResetCamera()
    cam.Azimuth(a.azimuth)
    cam.Elevation(a.elevation)
    cam.OrthogonalizeViewUp()
    ren.ResetCamera()
    cam.Zoom(0.95)

    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.AddRenderer(ren)
    win.SetSize(*a.size)
    win.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.Update()
    tmp = a.png + ".tmp.png"
    w = vtk.vtkPNGWriter()
    w.SetFileName(tmp)
    w.SetInputConnection(grab.GetOutputPort())
    w.Write()
    if not os.path.isfile(tmp) or os.path.getsize(tmp) == 0:
        print("render.py: %s: the image could not be written" % a.png, file=sys.stderr)
        return 1
    os.replace(tmp, a.png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
