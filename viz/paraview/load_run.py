"""Opens the VTK files of `sandpile vtk` in ParaView 5.11 (Debian `paraview`): spheres as glyphs
scaled by their radius and coloured by speed, the force network as tubes whose radius follows
|F_n|, and the walls. Run from a shell:

    pvpython viz/paraview/load_run.py out/base/vtk                 # writes out/base/vtk/scene.png
    pvpython viz/paraview/load_run.py out/base/vtk --state s.pvsm  # and a state for the GUI
                                                   # (paraview --state=s.pvsm, or File > Load State)

Debian's paraview conflicts with python3-vtk9 (which sandpile's build does not need); install it
on a machine of its own or in a container if both are wanted.
"""
import argparse
import os
import sys

from paraview.simple import (CellDatatoPointData, Calculator, ColorBy, GetActiveViewOrCreate,
                             GetAnimationScene, Glyph, PVDReader, Render, ResetCamera, SaveScreenshot,
                             SaveState, Show, Tube)


def load(vtk_dir, tube_radius_per_newton=None):
    """Builds the pipeline; returns (view, particles, network, walls). Missing series are skipped."""
    view = GetActiveViewOrCreate("RenderView")
    shown = {}

    particles_file = os.path.join(vtk_dir, "particles.pvd")
    if not os.path.exists(particles_file):
        sys.exit(f"{particles_file}: not found (write it with `sandpile vtk RUN --out {vtk_dir}`)")
    particles = PVDReader(FileName=particles_file)
    # The points carry `radius`; a unit-diameter sphere glyph scaled by 2 r is the particle itself.
    spheres = Glyph(Input=particles, GlyphType="Sphere")
    spheres.ScaleArray = ["POINTS", "radius"]
    spheres.ScaleFactor = 2.0
    spheres.GlyphMode = "All Points"
    spheres.GlyphType.Radius = 0.5
    spheres.GlyphType.ThetaResolution = 16
    spheres.GlyphType.PhiResolution = 12
    display = Show(spheres, view)
    ColorBy(display, ("POINTS", "speed"))
    display.SetScalarBarVisibility(view, True)
    shown["particles"] = spheres

    network_file = os.path.join(vtk_dir, "network.pvd")
    if os.path.exists(network_file):
        network = PVDReader(FileName=network_file)
        # Each contact line owns its two points, so cell-to-point data keeps every contact's force.
        on_points = CellDatatoPointData(Input=network)
        magnitude = Calculator(Input=on_points, ResultArrayName="normal_force_magnitude",
                               Function="mag(normal_force)")
        tubes = Tube(Input=magnitude)
        tubes.Scalars = ["POINTS", "normal_force_magnitude"]
        tubes.VaryRadius = "By Absolute Scalar"
        # "By Absolute Scalar": tube radius = Radius x |F_n|. By default the strongest contact of
        # the frame shown first gets 2 mm; --tube-radius-per-newton fixes the scale across runs.
        strongest = magnitude.PointData["normal_force_magnitude"].GetRange()[1]
        tubes.Radius = tube_radius_per_newton or (0.002 / strongest if strongest > 0 else 1e-3)
        tubes.NumberofSides = 8
        tube_display = Show(tubes, view)
        ColorBy(tube_display, ("POINTS", "normal_force_magnitude"))
        shown["network"] = tubes

    walls_file = os.path.join(vtk_dir, "walls.pvd")
    if os.path.exists(walls_file):
        walls = PVDReader(FileName=walls_file)
        wall_display = Show(walls, view)
        wall_display.Opacity = 0.25
        shown["walls"] = walls

    GetAnimationScene().UpdateAnimationUsingDataTimeSteps()
    GetAnimationScene().AnimationTime = GetAnimationScene().EndTime  # the final heap
    ResetCamera(view)
    return view, shown


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("vtk_dir", nargs="?", default=os.environ.get("SANDPILE_VTK", "."),
                        help="folder written by `sandpile vtk` (default: $SANDPILE_VTK or .)")
    parser.add_argument("--png", help="screenshot to write (default: VTK_DIR/scene.png)")
    parser.add_argument("--state", help="also save a ParaView state file (.pvsm) to open in the GUI")
    parser.add_argument("--tube-radius-per-newton", type=float, help="fix the tube scale (m/N) across runs")
    args = parser.parse_args()
    view, _ = load(args.vtk_dir, args.tube_radius_per_newton)
    Render(view)
    png = args.png or os.path.join(args.vtk_dir, "scene.png")
    SaveScreenshot(png, view, ImageResolution=[1400, 800])
    print("wrote", png)
    if args.state:
        SaveState(args.state)
        print("wrote", args.state)


if __name__ == "__main__":
    main()
