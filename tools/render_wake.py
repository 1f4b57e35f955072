#!/usr/bin/python3
"""Rendered 3-D pictures of a coupled run's wake (the paper's figure 11), drawn offscreen with VTK.

Usage: /usr/bin/python3 tools/render_wake.py OUTDIR [--phases 0,0.25,0.5,0.75] [--level 0.12]

Reads the run's VTK output (OUTDIR/fields/wake.pvd: vorticity on the flow grid, image data;
fields/skeleton.pvd, lines.pvd, feathers.pvd: the bird as poly data) and
OUTDIR/scenario.resolved.toml (the flapping frequency gait.f, for t/T), and writes
  plots/wake_3d.png         the wake at the requested phases t/T of the last period of the wake
                            series (2 x 2 panels for four phases; the nearest written time is
                            used and its t/T printed on the panel)
  plots/wake_3d_<k>.png     each panel alone, full size
What is drawn: iso-surfaces of the vorticity magnitude |omega| at `level` x its 99.9th
percentile over the grid (a robust maximum: the bound vorticity at the lines is far above the
wake's), coloured by the streamwise vorticity omega_X (blue < 0 < red: the two tip vortices and
the root vortices have opposite signs on each side), the skeleton, lifting lines and feathers of
the bird at the same step (dark grey). Camera: from above, behind and to the right of the bird,
looking forward-down, with the whole grid in view, so that the bird, both tip vortices and the
root vortices show. Frames: the flow frame D (X forward, Y right wing, Z down); the pictures are
drawn with up = -Z.

VTK needs an X display even offscreen (Debian's python3-vtk9 is built with GLX): without
$DISPLAY the script runs itself again under `xvfb-run` (package xvfb).
"""
import argparse
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET


def reexec_under_xvfb():
    if os.environ.get("DISPLAY") or os.environ.get("FLAPSIM_RENDER_NO_XVFB"):
        return
    env = dict(os.environ, FLAPSIM_RENDER_NO_XVFB="1")
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 1920x1440x24", sys.executable] + sys.argv
    sys.exit(subprocess.call(cmd, env=env))


def flapping_period(out):
    """T (s) = 1 / gait.f of the run's resolved scenario (4 Hz if it has no gait)."""
    import tomllib
    try:
        with open(os.path.join(out, "scenario.resolved.toml"), "rb") as f:
            sc = tomllib.load(f)
        return 1.0 / float(sc.get("gait", {}).get("f", 4.0))
    except (OSError, ValueError):
        return 0.25


def read_pvd(path):
    """[(time s, file path)] of a ParaView collection, in time order."""
    if not os.path.exists(path):
        return []
    root = ET.parse(path).getroot()
    base = os.path.dirname(path)
    out = [(float(d.get("timestep")), os.path.join(base, d.get("file")))
           for d in root.iter("DataSet")]
    return sorted(out)


def step_of(path):
    m = re.search(r"_(\d+)\.vt[ip]$", path)
    return int(m.group(1)) if m else -1


def nearest(series, step):
    """The file of `series` whose step number is nearest to `step` (None if the series is empty)."""
    if not series:
        return None
    return min(series, key=lambda tf: abs(step_of(tf[1]) - step))[1]


def choose_times(wake, period, phases):
    """For each phase, the wake file nearest to it within the last period of the series."""
    t_end = wake[-1][0]
    k_last = int(t_end / period + 1e-9)  # index of the period the last file lies in
    picks = []
    for ph in phases:
        target = (k_last + ph) * period
        if target > t_end + 1e-9:
            target -= period
        t, f = min(wake, key=lambda tf: abs(tf[0] - target))
        picks.append((t, f))
    return picks


def render(vti, birds, level, size, title):
    import vtk
    from vtk.util import numpy_support as ns
    import numpy as np

    r = vtk.vtkXMLImageDataReader()
    r.SetFileName(vti)
    r.Update()
    img = r.GetOutput()
    w = ns.vtk_to_numpy(img.GetPointData().GetArray("vorticity"))
    mag = np.sqrt((w * w).sum(axis=1))
    ref = float(np.percentile(mag, 99.9)) or 1.0
    a = ns.numpy_to_vtk(mag, deep=1)
    a.SetName("vorticity_magnitude")
    img.GetPointData().AddArray(a)
    wx = ns.numpy_to_vtk(np.ascontiguousarray(w[:, 0]), deep=1)
    wx.SetName("omega_x")
    img.GetPointData().AddArray(wx)
    img.GetPointData().SetActiveScalars("vorticity_magnitude")

    iso = vtk.vtkContourFilter()
    iso.SetInputData(img)
    iso.SetValue(0, level * ref)
    iso.ComputeNormalsOn()
    iso.Update()
    surf = iso.GetOutput()
    surf.GetPointData().SetActiveScalars("omega_x")

    lut = vtk.vtkLookupTable()
    lut.SetNumberOfTableValues(256)
    ctf = vtk.vtkColorTransferFunction()
    ctf.SetColorSpaceToDiverging()
    ctf.AddRGBPoint(0.0, 0.23, 0.30, 0.75)
    ctf.AddRGBPoint(0.5, 0.87, 0.87, 0.87)
    ctf.AddRGBPoint(1.0, 0.71, 0.02, 0.15)
    for i in range(256):
        c = ctf.GetColor(i / 255.0)
        lut.SetTableValue(i, c[0], c[1], c[2], 1.0)
    lut.Build()
    m = vtk.vtkPolyDataMapper()
    m.SetInputData(surf)
    m.SetLookupTable(lut)
    m.SetScalarModeToUsePointFieldData()
    m.SelectColorArray("omega_x")
    m.SetScalarRange(-0.3 * ref, 0.3 * ref)
    m.ScalarVisibilityOn()
    actor = vtk.vtkActor()
    actor.SetMapper(m)
    actor.GetProperty().SetOpacity(0.85)
    actor.GetProperty().SetSpecular(0.2)

    ren = vtk.vtkRenderer()
    ren.SetBackground(1.0, 1.0, 1.0)
    ren.AddActor(actor)
    bird_x = None
    for f in birds:
        if not f:
            continue
        pr = vtk.vtkXMLPolyDataReader()
        pr.SetFileName(f)
        pr.Update()
        if pr.GetOutput().GetNumberOfPoints() > 0:
            bb = pr.GetOutput().GetBounds()
            bird_x = max(bird_x if bird_x is not None else bb[0], 0.5 * (bb[0] + bb[1]))
        bm = vtk.vtkPolyDataMapper()
        bm.SetInputData(pr.GetOutput())
        bm.ScalarVisibilityOff()
        ba = vtk.vtkActor()
        ba.SetMapper(bm)
        ba.GetProperty().SetColor(0.15, 0.15, 0.15)
        ba.GetProperty().SetLineWidth(3.0)
        ba.GetProperty().SetPointSize(4.0)
        ren.AddActor(ba)

    # Outline of the flow grid, for scale.
    ol = vtk.vtkOutlineFilter()
    ol.SetInputData(img)
    om = vtk.vtkPolyDataMapper()
    om.SetInputConnection(ol.GetOutputPort())
    oa = vtk.vtkActor()
    oa.SetMapper(om)
    oa.GetProperty().SetColor(0.6, 0.6, 0.6)
    ren.AddActor(oa)

    txt = vtk.vtkTextActor()
    txt.SetInput(title)
    txt.GetTextProperty().SetFontSize(max(14, size[1] // 28))
    txt.GetTextProperty().SetColor(0, 0, 0)
    txt.SetDisplayPosition(12, 12)
    ren.AddActor2D(txt)

    # Camera: D has Z down; drawn with up = -Z, from ahead (+X) of the bird, to its right (+Y)
    # and above (-Z), looking back at the bird and down the wake; the wake's near part (two
    # spans) fills the picture.
    b = img.GetBounds()
    xb = bird_x if bird_x is not None else b[1] - 0.2 * (b[1] - b[0])
    span = b[3] - b[2]
    focal = [xb - 0.9 * span, 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])]
    cam = ren.GetActiveCamera()
    cam.SetFocalPoint(*focal)
    cam.SetPosition(focal[0] + 1.9 * span, focal[1] + 1.5 * span, focal[2] - 1.5 * span)
    cam.SetViewUp(0, 0, -1)
    cam.SetViewAngle(40)
    ren.ResetCameraClippingRange()

    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(size[0], size[1])
    win.AddRenderer(ren)
    win.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    return grab.GetOutput(), surf.GetNumberOfPoints()


def write_png(image, path):
    import vtk
    w = vtk.vtkPNGWriter()
    w.SetFileName(path)
    w.SetInputData(image)
    w.Write()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out", help="output folder of a coupled run")
    ap.add_argument("--phases", default="0,0.25,0.5,0.75",
                    help="t/T of the last period to draw (comma-separated)")
    ap.add_argument("--level", type=float, default=0.2,
                    help="iso-level as a fraction of the 99.9th percentile of |omega|")
    args = ap.parse_args()
    fields = os.path.join(args.out, "fields")
    wake = read_pvd(os.path.join(fields, "wake.pvd"))
    if not wake:
        print("render_wake: no fields/wake.pvd in %s: nothing drawn" % args.out)
        return 0
    reexec_under_xvfb()
    import vtk

    period = flapping_period(args.out)
    phases = [float(p) for p in args.phases.split(",") if p.strip()]
    picks = choose_times(wake, period, phases)
    bird = [read_pvd(os.path.join(fields, n + ".pvd")) for n in ("skeleton", "lines", "feathers")]
    os.makedirs(os.path.join(args.out, "plots"), exist_ok=True)
    size = (960, 720)
    panels = []
    for k, (t, f) in enumerate(picks):
        step = step_of(f)
        title = "t/T = %.2f   |omega| = %.2f x max" % ((t / period) % 1.0, args.level)
        img, npts = render(f, [nearest(s, step) for s in bird], args.level, size, title)
        write_png(img, os.path.join(args.out, "plots", "wake_3d_%d.png" % k))
        panels.append(img)
        print("render_wake: %s  t = %.4f s  (%d iso-surface points)" % (os.path.basename(f), t, npts))
    # Montage: two panels per row.
    rows = []
    for i in range(0, len(panels), 2):
        app = vtk.vtkImageAppend()
        app.SetAppendAxis(0)
        for p in panels[i:i + 2]:
            app.AddInputData(p)
        if len(panels[i:i + 2]) == 1 and len(panels) > 1:
            blank = vtk.vtkImageData()
            blank.DeepCopy(panels[i])
            blank.GetPointData().GetScalars().Fill(255)
            app.AddInputData(blank)
        app.Update()
        rows.append(app.GetOutput())
    col = vtk.vtkImageAppend()
    col.SetAppendAxis(1)
    for r in reversed(rows):  # VTK images grow upwards: first row on top
        col.AddInputData(r)
    col.Update()
    write_png(col.GetOutput(), os.path.join(args.out, "plots", "wake_3d.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
