"""The splash of an impact run in ParaView (docs/visualisation.md): the
grains of DIR/impact.pvd at the snapshot nearest TIME as Point Gaussian
spheres of their radius, the y < y_projectile half clipped away, coloured by
speed, with the projectile, seen from −y; written to OUT.png.

usage: xvfb-run -a pvbatch scripts/paraview-splash.py DIR OUT.png [TIME]"""
import os
import sys

from paraview.simple import (Clip, ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, GetScalarBar,
                             OpenDataFile, Render, ResetCamera, SaveScreenshot, Show)


def show_spheres(source, view):
    d = Show(source, view)
    d.SetRepresentationType("Point Gaussian")
    d.ShaderPreset = "Sphere"
    d.ScaleByArray = 1
    d.SetScaleArray = ["POINTS", "radius"]
    d.UseScaleFunction = 0  # the array as it is, times the Gaussian radius:
    d.GaussianRadius = 1.0  # each sphere its radius in metres
    return d


def main():
    run_dir, out = sys.argv[1], sys.argv[2]
    t_want = float(sys.argv[3]) if len(sys.argv) > 3 else 0.02
    grains = OpenDataFile(os.path.join(run_dir, "impact.pvd"))
    projectile = OpenDataFile(os.path.join(run_dir, "projectile.pvd"))
    times = list(grains.TimestepValues)
    t = min(times, key=lambda x: abs(x - t_want))
    projectile.UpdatePipeline(t)
    p = projectile.GetDataInformation().GetBounds()
    y_p = 0.5 * (p[2] + p[3])

    view = GetActiveViewOrCreate("RenderView")
    view.ViewTime = t
    view.ViewSize = [1000, 1000]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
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
    bar = GetScalarBar(lut, view)
    bar.Title = "speed [m/s]"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
    pr = show_spheres(projectile, view)
    ColorBy(pr, None)
    pr.AmbientColor = pr.DiffuseColor = [0.8, 0.1, 0.1]
    # side view from −y, parallel projection, centred on the projectile: the
    # crater and the splash above it, 7 cm high
    z_p = 0.5 * (p[4] + p[5])
    ResetCamera(view)
    focal = [view.CameraFocalPoint[0], y_p, z_p + 0.012]
    view.CameraFocalPoint = focal
    view.CameraPosition = [focal[0], focal[1] - 0.5, focal[2]]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 0.035
    Render(view)
    SaveScreenshot(out, view, ImageResolution=[1000, 1000])
    print(f"{out}: t = {t:.4f} s, y_p = {y_p:.4f} m, {cut.GetDataInformation().GetNumberOfPoints()} grains shown")


if __name__ == "__main__":
    main()
