# ParaView (pvbatch) script of the dam-overtopping tutorial: frames like
# Figures 7 and 10 of the seed paper, the particles coloured by their speed
# with the slide, the incline and the dam drawn as lines.
#
#     xvfb-run -a pvbatch renderFrames.py [case] [view] [t1,t2,...]
#
# case: the case folder (default: this script's folder); view: slide (the
# slide and its impact, Figure 7), dam (the overtopping, Figure 10) or all
# (the whole flume); times: the frames to render (default: the paper's
# times for the view).  Writes <case>/frames/<view>_<t>.png and prints, for
# each frame, the time shown, the number of points and the point arrays the
# reader sees (the test checks them).
import os
import sys

from paraview.simple import (
    ColorBy, GetActiveViewOrCreate, GetAnimationScene, GetColorTransferFunction,
    GetScalarBar, Hide, PVDReader, Render, SaveScreenshot, Show,
    UpdatePipeline, XMLPolyDataReader, servermanager,
)

here = os.path.dirname(os.path.abspath(__file__))
case = os.path.abspath(sys.argv[1]) if len(sys.argv) > 1 else here
view = sys.argv[2] if len(sys.argv) > 2 else "slide"
paperTimes = {
    "slide": [0.5, 0.74, 1.0, 1.26],        # Figure 7
    "dam": [3.0, 4.0, 4.6, 6.1],            # Figure 10
    "all": [0.5, 1.0, 2.0, 3.0],
}
# The window of each view (x0, x1, z0, z1) in metres
windows = {
    "slide": (-0.8, 1.6, -0.05, 1.0),
    "dam": (5.6, 9.0, -0.05, 1.0),
    "all": (-1.0, 9.0, -0.05, 1.2),
}
if view not in windows:
    sys.exit("renderFrames.py: unknown view '%s' (slide, dam or all)" % view)
times = (
    [float(t) for t in sys.argv[3].split(",")] if len(sys.argv) > 3
    else paperTimes[view]
)

vtkDir = os.path.join(case, "VTK")
series = os.path.join(vtkDir, "particles.vtp.series")
if not os.path.exists(series):
    sys.exit("renderFrames.py: no %s (run the case first)" % series)

# ParaView reads a .vtp.series as one time-dependent data set
particles = XMLPolyDataReader(FileName=[series])
walls = None
wallSeries = os.path.join(vtkDir, "walls.vtp.series")
if os.path.exists(wallSeries):
    walls = XMLPolyDataReader(FileName=[wallSeries])

rv = GetActiveViewOrCreate("RenderView")
rv.ViewSize = [1600, 700]
rv.Background = [1, 1, 1]
try:
    rv.UseColorPaletteForBackground = 0
except AttributeError:
    pass
rv.OrientationAxesVisibility = 0

pd = Show(particles, rv)
pd.SetRepresentationType("Points")
pd.PointSize = 3
ColorBy(pd, ("POINTS", "speed"))
lut = GetColorTransferFunction("speed")
lut.ApplyPreset("Jet", True)
lut.RescaleTransferFunction(0.0, 2.0)
bar = GetScalarBar(lut, rv)
bar.Title = "speed [m/s]"
bar.ComponentTitle = ""
bar.TitleColor = [0, 0, 0]
bar.LabelColor = [0, 0, 0]
pd.SetScalarBarVisibility(rv, True)

if walls is not None:
    wd = Show(walls, rv)
    wd.ColorArrayName = ["POINTS", ""]
    wd.AmbientColor = [0, 0, 0]
    wd.DiffuseColor = [0, 0, 0]
    wd.LineWidth = 3

x0, x1, z0, z1 = windows[view]
Render(rv)      # the first render resets the camera: set it after
rv.CameraPosition = [0.5*(x0 + x1), -20, 0.5*(z0 + z1)]
rv.CameraFocalPoint = [0.5*(x0 + x1), 0, 0.5*(z0 + z1)]
rv.CameraViewUp = [0, 0, 1]
rv.CameraParallelProjection = 1
rv.CameraParallelScale = 0.5*max(z1 - z0, (x1 - x0)*700.0/1600.0)

outDir = os.path.join(case, "frames")
os.makedirs(outDir, exist_ok=True)
available = list(particles.TimestepValues) if particles.TimestepValues else [0.0]

for t in times:
    # The written time nearest to the one asked for
    shown = min(available, key=lambda s: abs(s - t))
    rv.ViewTime = shown
    particles.UpdatePipeline(shown)
    if walls is not None:
        walls.UpdatePipeline(shown)
    data = servermanager.Fetch(particles)
    arrays = sorted(
        data.GetPointData().GetArrayName(i)
        for i in range(data.GetPointData().GetNumberOfArrays())
    )
    png = os.path.join(outDir, "%s_%g.png" % (view, t))
    SaveScreenshot(png, rv, ImageResolution=[1600, 700])
    print("frame t = %g (written %g): %d points, arrays %s -> %s"
          % (t, shown, data.GetNumberOfPoints(), ",".join(arrays), png))
