# SPDX-License-Identifier: Apache-2.0
"""Opens a Sluice case in ParaView with a sensible view: the particles of <case>/<case>.pvd, the
fluid coloured by velocity magnitude with a colour bar, the walls grey, the surfaces particleGen
placed grey and translucent, the camera on the whole tank, the animation over the case's times.

    paraview --script=view.py                     (a tutorial's view.py, in the ParaView GUI)
    etc/paraview/pvpython etc/paraview/viewCase.py <case> [options]       (headless)
    etc/paraview/pvpython etc/paraview/viewCase.py -help                  (the options)

Every tutorial has a view.py that runs this script on its own directory; in the GUI it sets up
the view and leaves it to you (play the animation, pick another array); with --screenshot FILE
the same view is drawn at the last written time (or --time) and written to FILE (a PNG), which
is how it is tested. The GUI and --screenshot go through the same code: only the image size
(the GUI's window, or --size) and the writing of the PNG differ.

View: the camera is fitted to the bounding box of every particle (fluid and walls) of the first
and last written times and of the placed surfaces, clear of the time at the top left and of the
colour bar on the right (etc/paraview/renderCase.py's fit_camera). A 2D case is seen face on
in parallel projection (the x-y plane); a 3D case from an oblique angle in perspective, z up
where gravity is along z (constant/fluidProperties), y up otherwise. The particles are drawn as
Point Gaussian discs (2D) or spheres (3D) of diameter dx, so that they keep their size as you
zoom.

Colour: the fluid (kind 0) by velocity magnitude (--field another array), ONE range for the
whole animation: that of the field over the fluid of every written time (--range MIN MAX sets
it); it does not rescale as the animation plays.

Walls: the wall and moving-wall particles (kind 1, 2) grey. In 3D the fixed walls between the
camera and the fluid (those whose normal, pointing into the fluid, points away from the camera)
are hidden so that the fluid shows; they are in the pipeline browser ("walls in front"), to
show when you turn the view round. The placed surfaces (postProcessing/geometry/, the .pvd's
parts 1, 2, ...) grey and translucent.
"""
import argparse
import math
import os
import sys
import xml.etree.ElementTree as ElementTree

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # renderCase.py's helpers
from renderCase import (BAR_STRIP, FLUID_ONLY, MARGIN, MOVING_ONLY, TOP_STRIP,  # noqa: E402
                        WALL_GREY, WALLS_ONLY, merge, place_camera, select_kind,
                        shade_by_facing, unit, white_view, written_times)
from paraview.simple import (AnnotateTime, Calculator, ColorBy, Delete, ExtractBlock,  # noqa: E402
                             GetActiveViewOrCreate, GetAnimationScene, GetColorTransferFunction,
                             GetOpacityTransferFunction, GetScalarBar, Hide, OpenDataFile,
                             Render, RenameSource, SaveScreenshot, SetActiveSource, Show,
                             Threshold)

SURFACE_GREY = [0.6, 0.6, 0.6]
SURFACE_OPACITY = 0.3
MOST_TIMES_FOR_RANGE = 100  # the colour range is taken over at most this many written times


class CaseError(Exception):
    """A case that cannot be shown (no .pvd, no time, no such array): the message says why."""


def find_pvd(case):
    """<case>/<case>.pvd, or the one .pvd in case (a copied case keeps its first name's)."""
    pvd = os.path.join(case, os.path.basename(case) + ".pvd")
    if os.path.isfile(pvd):
        return pvd
    found = sorted(f for f in os.listdir(case) if f.endswith(".pvd")) if os.path.isdir(case) else []
    if len(found) != 1:
        raise CaseError(f"{pvd} does not exist (run particleGen first, and the solver for "
                        f"the times after 0)" if not found else
                        f"{case} holds {len(found)} .pvd files ({', '.join(found)}): which one?")
    return os.path.join(case, found[0])


def script_directory():
    """The folder of the script the ParaView GUI was started with (paraview --script=FILE), which
    ParaView 5.11 does not tell the script (it has no __file__); the current directory if the
    command line does not say."""
    try:
        with open("/proc/self/cmdline", "rb") as f:
            args = f.read().decode(errors="replace").split("\0")
    except OSError:
        return os.getcwd()
    for i, arg in enumerate(args):
        if arg.startswith("--script="):
            return os.path.dirname(os.path.abspath(arg[len("--script="):]))
        if arg == "--script" and i + 1 < len(args):
            return os.path.dirname(os.path.abspath(args[i + 1]))
    return os.getcwd()


def placed_parts(pvd):
    """The numbers of the .pvd's parts other than 0 (the placed surfaces), in order."""
    root = ElementTree.parse(pvd).getroot()
    return sorted({int(d.get("part")) for d in root.iter("DataSet") if d.get("part", "0") != "0"})


def sampled(times, most):
    """At most `most` of times, evenly spread, the first and last always in."""
    if len(times) <= most:
        return list(times)
    picks = {round(i * (len(times) - 1) / (most - 1)) for i in range(most)}
    return [times[i] for i in sorted(picks)]


def show_points(source, view, radius, flat):
    """source's points as Point Gaussian discs (2D) or spheres (3D) of the given radius in
    metres: they keep their size in the picture relative to the tank as the view zooms."""
    shown = Show(source, view)
    shown.SetRepresentationType("Point Gaussian")
    shown.ShaderPreset = "Plain circle" if flat else "Sphere"
    shown.GaussianRadius = radius
    shown.ScaleByArray = 0
    shown.Opacity = 1
    return shown


def show_grey(source, view, radius, flat):
    shown = show_points(source, view, radius, flat)
    shown.ColorArrayName = ["POINTS", ""]  # a solid colour (ColorBy(shown, None) fails in 5.11)
    shown.AmbientColor = WALL_GREY
    shown.DiffuseColor = WALL_GREY
    return shown


def view_case(case, screenshot=None, size=(1280, 720), field="velocity", time=None,
              value_range=None, gui=False):
    """Sets up the view of case in the active render view (made if there is none) and returns
    the view; with screenshot, draws it at the time shown and writes the PNG. time: the
    written time nearest to it is shown (default: the last one)."""
    case = os.path.abspath(case)
    name = os.path.basename(case)
    pvd = find_pvd(case)
    times = written_times(pvd)
    if not times:
        raise CaseError(f"{pvd} lists no time")
    values = [t for t, _ in times]
    shown_time = values[-1] if time is None else min(values, key=lambda t: abs(t - time))
    if time is not None and abs(shown_time - time) > 1e-9 * max(1.0, abs(time)):
        print(f"viewCase: t = {time:g} s is not written; showing the nearest, "
              f"t = {shown_time:g} s")

    # The pipeline: the .pvd (every time, its parts), the particles (part 0), fluid and walls.
    reader = OpenDataFile(pvd)
    RenameSource(os.path.basename(pvd), reader)
    parts = placed_parts(pvd)
    particles = reader
    surfaces = None
    if parts:  # a multiblock of the parts: Block0 the particles, Block1, ... the surfaces
        particles = ExtractBlock(Input=reader)
        particles.Selectors = ["/Root/Block0"]
        RenameSource("particles", particles)
        surfaces = ExtractBlock(Input=reader)
        surfaces.Selectors = [f"/Root/Block{p}" for p in parts]
        RenameSource("placed surfaces", surfaces)
    particles.UpdatePipeline(values[0])
    arrays = particles.PointData.keys()
    if field not in arrays:
        raise CaseError(f"{times[0][1]} has no array '{field}'; it has: {', '.join(arrays)}")
    vector = particles.PointData[field].GetNumberOfComponents() > 1
    kinds = "kind" in arrays and field != "kind"  # fluid coloured, walls grey

    # The first written time on its own: the particle spacing and the wall normals.
    first = OpenDataFile(os.path.join(case, times[0][1]))
    RenameSource(f"{times[0][1]} (walls)", first)
    first.UpdatePipeline()
    dx = None
    if "particleSpacing" in first.FieldData.keys():
        dx = first.FieldData["particleSpacing"].GetRange(0)[0]

    # The box: every particle of the first and last times and the surfaces.
    box = None
    for t in sorted({values[0], values[-1]}):
        particles.UpdatePipeline(t)
        box = merge(box, particles.GetDataInformation().GetBounds())
    if surfaces is not None:
        surfaces.UpdatePipeline(values[0])
        box = merge(box, surfaces.GetDataInformation().GetBounds())
    if box is None:
        raise CaseError(f"{pvd}: no particle at the first and last times")
    flat = box[5] - box[4] < 1e-12
    if dx is None:  # an estimate: 1/100 of the box's largest side
        dx = 0.01 * max(box[1] - box[0], box[3] - box[2], box[5] - box[4], 1e-9)

    fluid = select_kind(particles, FLUID_ONLY) if kinds else particles
    if fluid is not particles:
        RenameSource("fluid", fluid)

    # One colour range for the whole animation: the field over the fluid of every time.
    if value_range:
        low, high = value_range
    else:
        low, high = math.inf, -math.inf
        for t in sampled(values, MOST_TIMES_FOR_RANGE):
            fluid.UpdatePipeline(t)
            if fluid.GetDataInformation().GetNumberOfPoints() == 0:
                continue
            if field in fluid.PointData.keys():
                found = fluid.PointData[field].GetRange(-1)
                low, high = min(low, found[0]), max(high, found[1])
        if low > high:  # no fluid at any time
            low, high = 0.0, 1.0
    if high - low <= 1e-12 * max(1.0, abs(low), abs(high)):  # one value (at rest, say)
        high = low + (abs(low) * 1e-3 if low else 1.0)

    # The view, the camera (before anything is drawn: no reset at the first render).
    view = GetActiveViewOrCreate("RenderView")
    if not gui:
        view.ViewSize = list(size)
    else:
        size = [int(s) for s in view.ViewSize]
        if size[0] < BAR_STRIP + 2 * MARGIN + 16 or size[1] < TOP_STRIP + 2 * MARGIN + 16:
            size = [1280, 720]  # not laid out yet: the common shape
    white_view(view)
    place_camera(view, box, size, flat, case)
    radius = 0.5 * dx

    if surfaces is not None:  # the geometry of surface and polygon regions
        shown = Show(surfaces, view)
        shown.SetRepresentationType("Surface")
        shown.ColorArrayName = ["POINTS", ""]
        shown.AmbientColor = SURFACE_GREY
        shown.DiffuseColor = SURFACE_GREY
        shown.Opacity = SURFACE_OPACITY

    # The walls. 2D: every wall particle at each time. 3D: the fixed walls from the first time,
    # those facing the camera (by their normals) shaded, those in front of the fluid hidden;
    # the moving walls at each time.
    if not kinds:
        Delete(first)
    else:
        if flat or "normal" not in first.PointData.keys():
            if not flat:
                print(f"viewCase: {times[0][1]} has no wall normals: all the walls are drawn, "
                      f"and those in front hide the fluid", file=sys.stderr)
            walls = select_kind(particles, WALLS_ONLY)
            RenameSource("walls", walls)
            show_grey(walls, view, radius, flat)
            Delete(first)
        else:
            towards = unit([p - f for p, f in zip(view.CameraPosition, view.CameraFocalPoint)])
            facing = Calculator(Input=first)
            facing.ResultArrayName = "facingCamera"
            facing.Function = " + ".join(f"({c:.6g})*normal_{x}" for c, x in zip(towards, "XYZ"))
            RenameSource("facing the camera", facing)
            fixed = Threshold(Input=facing)
            fixed.Scalars = ["POINTS", "kind"]
            fixed.ThresholdMethod = "Between"
            fixed.LowerThreshold = 0.5
            fixed.UpperThreshold = 1.5
            RenameSource("fixed walls", fixed)
            behind = Threshold(Input=fixed)
            behind.Scalars = ["POINTS", "facingCamera"]
            behind.ThresholdMethod = "Above Upper Threshold"
            behind.UpperThreshold = -1e-3
            RenameSource("walls behind the fluid", behind)
            front = Threshold(Input=fixed)
            front.Scalars = ["POINTS", "facingCamera"]
            front.ThresholdMethod = "Below Lower Threshold"
            front.LowerThreshold = -1e-3
            RenameSource("walls in front (hidden)", front)
            shade_by_facing(show_grey(behind, view, radius, flat), view)
            show_grey(front, view, radius, flat)
            Hide(front, view)
            moving = select_kind(particles, MOVING_ONLY)
            RenameSource("moving walls", moving)
            show_grey(moving, view, radius, flat)

    # The fluid, coloured; one range, kept as the animation plays.
    display = show_points(fluid, view, radius, flat)
    ColorBy(display, ("POINTS", field, "Magnitude") if vector else ("POINTS", field))
    lookup = GetColorTransferFunction(field)
    lookup.AutomaticRescaleRangeMode = "Never"
    lookup.RescaleTransferFunction(low, high)
    GetOpacityTransferFunction(field).RescaleTransferFunction(low, high)
    display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lookup, view)
    bar.Title = field
    bar.ComponentTitle = "magnitude" if vector else ""
    bar.TitleColor = [0, 0, 0]
    bar.LabelColor = [0, 0, 0]
    bar.RangeLabelFormat = "%-.4g"
    bar.Orientation = "Vertical"
    bar.WindowLocation = "Any Location"
    length = 0.6 * (size[1] - TOP_STRIP - 2 * MARGIN) / size[1]
    bar.Position = [(size[0] - BAR_STRIP + 24) / size[0],
                    (MARGIN + 0.5 * (size[1] - TOP_STRIP - 2 * MARGIN)) / size[1] - 0.5 * length]
    bar.ScalarBarLength = length

    # The case's name and the time, which follows the animation.
    label = AnnotateTime()
    label.Format = f"{name}   t = {{time:g}} s   colour: {field}" + (" magnitude" if vector else "")
    RenameSource("time", label)
    label_display = Show(label, view)
    label_display.Color = [0, 0, 0]
    label_display.FontSize = 14
    label_display.WindowLocation = "Upper Left Corner"

    # The animation: the case's written times, at the time shown.
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = shown_time
    view.ViewTime = shown_time
    SetActiveSource(fluid)  # the one the GUI's colour-map and properties panels show
    print(f"viewCase: {name}, {len(values)} written time(s) from {values[0]:g} to "
          f"{values[-1]:g} s, shown at {shown_time:g} s; {field}"
          f"{' magnitude' if vector else ''} coloured from {low:.6g} to {high:.6g}; the view "
          f"holds x {box[0]:.6g} to {box[1]:.6g}, y {box[2]:.6g} to {box[3]:.6g}"
          + ("" if flat else f", z {box[4]:.6g} to {box[5]:.6g}"))
    Render(view)
    if screenshot:
        folder = os.path.dirname(os.path.abspath(screenshot))
        os.makedirs(folder, exist_ok=True)
        SaveScreenshot(screenshot, view, ImageResolution=list(size))
        print(f"wrote {screenshot}")
    elif not gui:
        print("viewCase: no --screenshot FILE given, so nothing is written (in the ParaView "
              "GUI: paraview --script=view.py)")
    return view


def parse_arguments(argv, case_given, field="velocity"):
    docs = __doc__.split("\n\n")
    p = argparse.ArgumentParser(
        prog="view.py" if case_given else "viewCase.py", add_help=False, description=docs[0],
        epilog="\n\n".join(docs[2:]), formatter_class=argparse.RawDescriptionHelpFormatter)
    if not case_given:
        p.add_argument("case", help="the case folder (it holds <case>.pvd and the time "
                                    "directories)")
    p.add_argument("-h", "-help", "--help", action="help", help="show this help and exit")
    p.add_argument("--screenshot", metavar="FILE",
                   help="draw the view (at the last written time, or --time) into the PNG "
                        "FILE instead of leaving it on screen")
    p.add_argument("--size", type=int, nargs=2, default=[1280, 720], metavar=("W", "H"),
                   help="the --screenshot's size in pixels (default: 1280 720)")
    p.add_argument("--field", default=field, metavar="NAME",
                   help="the array to colour the fluid by: velocity, pressure, density, ...; "
                        f"a vector by its magnitude (default: {field})")
    p.add_argument("--time", type=float, metavar="T",
                   help="the time shown, the nearest written one (default: the last)")
    p.add_argument("--range", type=float, nargs=2, metavar=("MIN", "MAX"),
                   help="the colour range (default: the field's range over the fluid of "
                        "every written time)")
    a = p.parse_args(argv)
    if a.size[0] < BAR_STRIP + 2 * MARGIN + 16 or a.size[1] < TOP_STRIP + 2 * MARGIN + 16:
        p.error(f"--size {a.size[0]} {a.size[1]} is too small (at least "
                f"{BAR_STRIP + 2 * MARGIN + 16} x {TOP_STRIP + 2 * MARGIN + 16} pixels)")
    if a.range and not a.range[0] < a.range[1]:
        p.error(f"--range {a.range[0]:g} {a.range[1]:g}: MIN must be below MAX")
    return a


def main(argv=None, case=None, gui=False, field="velocity"):
    """The command line (argv, sys.argv[1:] by default; a tutorial's view.py gives its case,
    and may give another default field). gui: run inside the ParaView GUI (paraview
    --script=view.py): no options, the GUI's window size, and an error raised rather than an
    exit (a SystemExit would close ParaView)."""
    if gui:
        argv = []
    elif argv is None:
        argv = sys.argv[1:]
    a = parse_arguments(argv, case is not None, field)
    try:
        view_case(case if case is not None else a.case, screenshot=a.screenshot, size=a.size,
                  field=a.field, time=a.time, value_range=a.range, gui=gui)
    except CaseError as error:
        if gui:
            raise RuntimeError(f"viewCase: {error}") from None
        sys.exit(f"viewCase: {error}")


def run_tutorial(namespace, field="velocity"):
    """A tutorial's view.py: `namespace` its globals(). Run by pvpython (its own folder the case,
    its command line the options) or inside the ParaView GUI (paraview --script=view.py, where
    ParaView 5.11 gives sys.argv [''] and no __file__; later versions run the script as
    "__vtkconsole__"): the folder comes from ParaView's command line then."""
    argv = getattr(sys, "argv", None) or [""]
    gui = namespace.get("__name__") != "__main__" or not argv[0]
    here = namespace.get("__file__")
    case = os.path.dirname(os.path.abspath(here)) if here else script_directory()
    main(argv[1:], case=case, gui=gui, field=field)


if __name__ == "__main__":
    main()
