# Renders one output step of dem_platform --vtk-every/--vtk-dir with ParaView, off screen: the
# discs coloured by speed, the contacts (force chains) as lines from light grey to black by
# their normal force.
#   xvfb-run -a -s "-screen 0 1920x1080x24" pvpython scripts/render_paraview.py DIR STEP OUT.png [reference]
# (Debian 12: packages paraview and python3-paraview; their build renders through X only, so
# `pvpython --force-offscreen-rendering` crashes there and xvfb-run supplies the display.) With
# `reference` the float reference's files of that step (written with --debugger) are rendered.
# docs/visualisation.md gives the commands that made docs/img/paraview-benchmark.png.
import os
import sys

from paraview import servermanager
from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction, GetScalarBar,
                             LegacyVTKReader, Render, SaveScreenshot, Show)
from vtkmodules.util import numpy_support

if len(sys.argv) < 4:
    sys.exit("usage: render_paraview.py DIR STEP OUT.png [reference]")
vtk_dir, step, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
prefix = "reference_" if len(sys.argv) > 4 and sys.argv[4] == "reference" else ""
particles_file = os.path.join(vtk_dir, "%sstep_%08d.vtk" % (prefix, step))
contacts_file = os.path.join(vtk_dir, "%scontacts_%08d.vtk" % (prefix, step))
for f in (particles_file, contacts_file):
    if not os.path.isfile(f):
        sys.exit("render_paraview.py: no file %s" % f)

view = CreateView("RenderView")
view.ViewSize = [1800, 560]
view.OrientationAxesVisibility = 0
view.Background = [1.0, 1.0, 1.0]
try:  # ParaView >= 5.10 picks the background from a palette unless told otherwise
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass

# Discs: point Gaussians drawn as plain circles of the disc's radius, coloured by speed.
particles = LegacyVTKReader(FileNames=[particles_file])
pd = Show(particles, view)
pd.SetRepresentationType("Point Gaussian")
pd.ShaderPreset = "Plain circle"
pd.ScaleByArray = 1
pd.SetScaleArray = ["POINTS", "radius"]
pd.GaussianRadius = 1.0
ColorBy(pd, ("POINTS", "speed"))
speed = GetColorTransferFunction("speed")
speed.ApplyPreset("Viridis (matplotlib)", True)
pd.RescaleTransferFunctionToDataRange(False, True)
bar = GetScalarBar(speed, view)
bar.Title = "speed (m/s)"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
bar.WindowLocation = "Any Location"
bar.Orientation = "Horizontal"
bar.Position = [0.05, 0.02]
bar.ScalarBarLength = 0.3
pd.SetScalarBarVisibility(view, True)

# Force chains: one line per touching contact, above the discs, coloured by the normal force.
contacts = LegacyVTKReader(FileNames=[contacts_file])
cd = Show(contacts, view)
cd.SetRepresentationType("Wireframe")
cd.LineWidth = 2.5
ColorBy(cd, ("CELLS", "normal_force"))
fn = GetColorTransferFunction("normal_force")
cd.RescaleTransferFunctionToDataRange(False, True)
# Light grey (weak) to black (strong), saturating at the 90th percentile so that the chains, not
# the few strongest contacts, set the scale.
forces = sorted(numpy_support.vtk_to_numpy(
    servermanager.Fetch(contacts).GetCellData().GetArray("normal_force")).tolist() or [0.0, 1.0])
hi = max(forces[int(0.9 * (len(forces) - 1))], 1e-30)
fn.RGBPoints = [0.0, 0.85, 0.85, 0.85, hi, 0.0, 0.0, 0.0]
fn.AutomaticRescaleRangeMode = "Never"
fbar = GetScalarBar(fn, view)
fbar.Title = "contact normal force (N, black from the 90th percentile)"
fbar.ComponentTitle = ""
fbar.TitleColor = fbar.LabelColor = [0.0, 0.0, 0.0]
fbar.WindowLocation = "Any Location"
fbar.Orientation = "Horizontal"
fbar.Position = [0.55, 0.02]
fbar.ScalarBarLength = 0.3
cd.SetScalarBarVisibility(view, True)
try:  # lines drawn over the discs in the same plane
    cd.Translation = [0.0, 0.0, 0.01]
except AttributeError:
    pass

# 2-D: looking down z, parallel projection, the whole domain with a margin for the colour bars.
Render(view)
b = particles.GetDataInformation().GetBounds()
cx, cy = (b[0] + b[1]) / 2, (b[2] + b[3]) / 2
aspect = view.ViewSize[0] / float(view.ViewSize[1])
half = max((b[3] - b[2]) * 0.5 * 1.35, (b[1] - b[0]) * 0.5 / aspect * 1.02)
view.CameraParallelProjection = 1
view.CameraPosition = [cx, cy - 0.12 * half, 100.0]
view.CameraFocalPoint = [cx, cy - 0.12 * half, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraParallelScale = half
Render(view)
SaveScreenshot(out, view, ImageResolution=view.ViewSize)
print("render_paraview.py: %s" % out)
