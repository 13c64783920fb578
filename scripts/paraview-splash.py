"""The splash of an impact run in ParaView (docs/visualisation.md): the
grains of DIR/impact.pvd at the snapshot nearest TIME as Point Gaussian
spheres of their radius, the y < y_projectile half clipped away, coloured by
speed, with the projectile, seen from −y; written to OUT.png.

usage: xvfb-run -a pvpython scripts/paraview-splash.py DIR OUT.png [TIME]"""
import os
import sys

from paraview.simple import (Clip, ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, OpenDataFile, Render,
                             SaveScreenshot, Show)


def show_spheres(source, view):
    d = Show(source, view)
    d.SetRepresentationType("Point Gaussian")
    d.ShaderPreset = "Sphere"
    d.ScaleByArray = 1
    d.SetScaleArray = ["POINTS", "radius"]
    d.UseScaleFunction = 0  # the radius in metres, as it is
    return d


def main():
    run_dir, out = sys.argv[1], sys.argv[2]
    t_want = float(sys.argv[3]) if len(sys.argv) > 3 else 0.02
    grains = OpenDataFile(os.path.join(run_dir, "impact.pvd"))
    projectile = OpenDataFile(os.path.join(run_dir, "projectile.pvd"))
    times = list(grains.TimestepValues)
    t = min(times, key=lambda x: abs(x - t_want))
    projectile.UpdatePipeline(t)
    p = projectile.GetPointDataInformation().DataInformation.GetBounds()
    y_p = 0.5 * (p[2] + p[3])

    view = GetActiveViewOrCreate("RenderView")
    view.ViewTime = t
    view.ViewSize = [1200, 900]
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    cut = Clip(Input=grains)
    cut.ClipType = "Plane"
    cut.ClipType.Origin = [0.0, y_p, 0.0]
    cut.ClipType.Normal = [0.0, 1.0, 0.0]
    cut.Invert = 0  # keep y ≥ y_p
    cut.Crinkleclip = 1
    g = show_spheres(cut, view)
    ColorBy(g, ("POINTS", "velocity", "Magnitude"))
    lut = GetColorTransferFunction("velocity")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lut.RescaleTransferFunction(0.0, 0.5)
    g.SetScalarBarVisibility(view, True)
    bar = lut.GetScalarBar(view) if hasattr(lut, "GetScalarBar") else None
    if bar is not None:
        bar.Title = "speed [m/s]"
        bar.ComponentTitle = ""
        bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
    pr = show_spheres(projectile, view)
    pr.AmbientColor = pr.DiffuseColor = [0.8, 0.1, 0.1]
    ColorBy(pr, None)
    view.ResetCamera()
    cam = view.GetActiveCamera()
    cam.SetFocalPoint(*view.CameraFocalPoint)
    view.CameraPosition = [view.CameraFocalPoint[0], view.CameraFocalPoint[1] - 0.25, view.CameraFocalPoint[2]]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.ResetCamera()
    Render(view)
    SaveScreenshot(out, view, ImageResolution=[1200, 900])
    print(f"{out}: t = {t:.4f} s, y_p = {y_p:.4f} m")


if __name__ == "__main__":
    main()
