# SPDX-License-Identifier: Apache-2.0
"""Renders a Sluice case to PNG frames with ParaView: the particles of <case>/<case>.pvd, the
fluid coloured by an array (velocity magnitude by default), the walls grey, the time written
on each frame; with --video, an animation of the frames (ffmpeg).

    etc/paraview/pvpython etc/paraview/renderCase.py <case> [options]
    etc/paraview/pvpython etc/paraview/renderCase.py -help      (the options)

Frames: one PNG per chosen time (--times, the nearest written time of each; --all, every
written time; the last time by default), <output>/<field>_<time>.png, <time> the time
directory's name. --output names a folder (<case>/frames by default), never a file.

View: every frame has the same camera, fitted to the bounding box of every particle (fluid and
walls) at the rendered times and at the first and last written times, and of the surfaces
particleGen placed: the whole tank stays in view while the fluid moves. The time is written
at the top left and the colour bar sits in a strip on the right, outside that box. A 2D case is
seen face on (the x-y plane); a 3D case from an oblique angle, z up where gravity is along z
(constant/fluidProperties), y up otherwise, the walls between the camera and the fluid left
out (by the wall normals of the first written time).

Colour: ONE colour range for all the frames, so that a colour means the same value in every
frame: by default the range of the field over the fluid particles of every frame rendered
(read from all the chosen times before the first frame is drawn); --range MIN MAX sets it.
A vector is coloured by its magnitude. --field kind colours every particle by its kind.

Walls: the wall and moving-wall particles (kind 1, 2) are drawn grey (--no-walls hides them);
the surfaces particleGen placed (postProcessing/geometry/, the .pvd's parts 1, 2, ...) grey and
translucent.

Video: --video FILE (.mp4, .webm, .gif, ...) runs ffmpeg on the frames, --fps per second; it
renders every written time unless --times is given. Without ffmpeg on PATH the frames are
still written, and renderCase says so and exits with status 1.

Prints the files it wrote.
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ElementTree

from paraview.simple import (Calculator, ColorBy, Delete, GetActiveViewOrCreate,
                             GetColorTransferFunction, GetOpacityTransferFunction, GetScalarBar,
                             OpenDataFile, Render, SaveScreenshot, Show, Text, Threshold)

FLUID_ONLY = "fluid"    # kind 0
WALLS_ONLY = "walls"    # kind 1 and 2
MOVING_ONLY = "moving"  # kind 2
WALL_GREY = [0.62, 0.62, 0.62]
TOP_STRIP = 44          # pixels kept free at the top for the time
BAR_STRIP = 150         # pixels kept free on the right for the colour bar
MARGIN = 12             # pixels round the particles' box


def written_times(pvd):
    """(time, file) of the particles (part 0) of every DataSet of a .pvd, in time order."""
    root = ElementTree.parse(pvd).getroot()
    sets = [(float(d.get("timestep")), d.get("file")) for d in root.iter("DataSet")
            if d.get("part", "0") == "0"]
    return sorted(sets)


def up_axis(case):
    """The axis against the case's gravity (constant/fluidProperties): 1 (y) unless gravity
    is along z."""
    try:
        import yaml
        with open(os.path.join(case, "constant", "fluidProperties")) as f:
            g = [float(v) for v in yaml.safe_load(f)["gravity"]]
    except (OSError, KeyError, TypeError, ValueError, ImportError):
        return 1
    return 2 if len(g) == 3 and abs(g[2]) > max(abs(g[0]), abs(g[1])) else 1


def placed_surfaces(pvd):
    """The surfaces particleGen placed (the .pvd's parts 1, 2, ...), each file once."""
    root = ElementTree.parse(pvd).getroot()
    return sorted({d.get("file") for d in root.iter("DataSet") if d.get("part", "0") != "0"})


def select_kind(source, which):
    """A Threshold of source on its kind array: the fluid (0), the walls (1, 2) or the moving
    walls (2). The range is set after creation: ParaView resets one given to the constructor."""
    picked = Threshold(Input=source)
    picked.Scalars = ["POINTS", "kind"]
    if which == FLUID_ONLY:
        picked.ThresholdMethod = "Below Lower Threshold"
        picked.LowerThreshold = 0.5
    else:
        picked.ThresholdMethod = "Above Upper Threshold"
        picked.UpperThreshold = 1.5 if which == MOVING_ONLY else 0.5
    return picked


def merge(box, other):
    """The bounding box of two boxes [xmin, xmax, ymin, ymax, zmin, zmax]; None is empty."""
    if other is None or other[0] > other[1]:
        return box
    if box is None:
        return list(other)
    return [min(box[i], other[i]) if i % 2 == 0 else max(box[i], other[i]) for i in range(6)]


def unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return [c / n for c in v]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def fit_camera(view, box, size, towards, up, parallel):
    """Points the camera along -towards (from the box towards the camera), up as given, and
    fits the 8 corners of box into the image of size [w, h] less the strips at the top (the
    time) and on the right (the colour bar). Returns the pixels per metre at the box's centre."""
    w, h = size
    x0, y0, x1, y1 = MARGIN, MARGIN, w - BAR_STRIP, h - TOP_STRIP  # pixels, from the bottom left
    forward = unit([-c for c in towards])
    up = unit([u - dot(up, forward) * f for u, f in zip(up, forward)])
    right = cross(forward, up)
    centre = [0.5 * (box[0] + box[1]), 0.5 * (box[2] + box[3]), 0.5 * (box[4] + box[5])]
    corners = [[box[i], box[2 + j], box[4 + k]] for i in (0, 1) for j in (0, 1) for k in (0, 1)]
    diagonal = max(math.dist(box[0::2], box[1::2]), 1e-9)
    aim = [0.5 * (x0 + x1), 0.5 * (y0 + y1)]
    room = [x1 - x0, y1 - y0]
    if parallel:  # world to pixels is linear: fit in one step
        along_r = [dot(p, right) for p in corners]
        along_u = [dot(p, up) for p in corners]
        metres = max((max(along_r) - min(along_r)) / room[0],
                     (max(along_u) - min(along_u)) / room[1], 1e-12)  # per pixel
        r = 0.5 * (max(along_r) + min(along_r)) - (aim[0] - 0.5 * w) * metres
        u = 0.5 * (max(along_u) + min(along_u)) - (aim[1] - 0.5 * h) * metres
        focal = [r * a + u * b + dot(centre, forward) * c for a, b, c in zip(right, up, forward)]
        view.CameraParallelProjection = 1
        view.CameraParallelScale = 0.5 * h * metres
        view.CameraFocalPoint = focal
        view.CameraPosition = [f - 2 * diagonal * c for f, c in zip(focal, forward)]
        view.CameraViewUp = up
        return 1 / metres
    # Perspective: move the camera along the view (the size) and across it (the place) until
    # the corners' image fills the room; a few steps converge.
    view.CameraParallelProjection = 0
    scale = 0.5 * h / math.tan(math.radians(0.5 * view.CameraViewAngle))  # pixels per x/z
    focal, distance = list(centre), 3 * diagonal
    for _ in range(40):
        eye = [f - distance * c for f, c in zip(focal, forward)]
        px, py = [], []
        for p in corners:
            d = [a - b for a, b in zip(p, eye)]
            z = max(dot(d, forward), 1e-9)
            px.append(0.5 * w + scale * dot(d, right) / z)
            py.append(0.5 * h + scale * dot(d, up) / z)
        ratio = max((max(px) - min(px)) / room[0], (max(py) - min(py)) / room[1])
        shift = [0.5 * (max(px) + min(px)) - aim[0], 0.5 * (max(py) + min(py)) - aim[1]]
        metres = distance / scale  # per pixel at the focal distance
        focal = [f + shift[0] * metres * a + shift[1] * metres * b
                 for f, a, b in zip(focal, right, up)]
        distance *= ratio
        if abs(ratio - 1) < 1e-4 and abs(shift[0]) + abs(shift[1]) < 0.1:
            break
    view.CameraFocalPoint = focal
    view.CameraPosition = [f - distance * c for f, c in zip(focal, forward)]
    view.CameraViewUp = up
    return scale / dot([c - e for c, e in zip(centre, view.CameraPosition)], forward)


def white_view(view):
    """No axes, a white background, and no camera reset at the first render (the camera set
    by place_camera stays)."""
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    try:
        from paraview.simple import _DisableFirstRenderCameraReset
        _DisableFirstRenderCameraReset()
    except ImportError:
        pass


def place_camera(view, box, size, flat, case):
    """The camera on `box`: a 2D case face on (the x-y plane, parallel projection), a 3D one
    from the front, the right and a little above, the up axis against gravity. Returns
    fit_camera's pixels per metre."""
    if flat:
        return fit_camera(view, box, size, [0, 0, 1], [0, 1, 0], parallel=True)
    if up_axis(case) == 2:  # z up: from the front (-y)
        return fit_camera(view, box, size, [0.8, -1.6, 0.9], [0, 0, 1], parallel=False)
    return fit_camera(view, box, size, [0.8, 0.9, 1.6], [0, 1, 0], parallel=False)  # y up


def shade_by_facing(shown, view):
    """Grey walls shaded by the way each faces the camera (array facingCamera), so that the
    floor, the back walls and an obstacle, grey alike, stand apart."""
    ColorBy(shown, ("POINTS", "facingCamera"))
    shade = GetColorTransferFunction("facingCamera")
    shade.ApplyPreset("Grayscale", True)
    shade.AutomaticRescaleRangeMode = "Never"
    shade.RescaleTransferFunction(-0.6, 1.4)
    shown.SetScalarBarVisibility(view, False)


def field_range(source, field):
    """The range of field (its magnitude for a vector) over source's points; None if none."""
    source.UpdatePipeline()
    if source.GetDataInformation().GetNumberOfPoints() == 0 or field not in source.PointData.keys():
        return None
    return list(source.PointData[field].GetRange(-1))


def parse_arguments():
    docs = __doc__.split("\n\n")
    p = argparse.ArgumentParser(
        prog="renderCase.py", add_help=False, description=docs[0],
        epilog="\n\n".join(docs[2:]), formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("case", help="the case folder (it holds <case>.pvd and the time directories)")
    p.add_argument("-h", "-help", "--help", action="help", help="show this help and exit")
    p.add_argument("--field", default="velocity", metavar="NAME",
                   help="the array to colour the fluid by: velocity, pressure, density, kind, "
                        "...; a vector by its magnitude (default: velocity)")
    p.add_argument("--times", type=float, nargs="+", metavar="T",
                   help="the times to render, each the nearest written time (default: the last "
                        "written time; every written time with --video)")
    p.add_argument("--all", action="store_true", help="render every written time")
    p.add_argument("--range", type=float, nargs=2, metavar=("MIN", "MAX"),
                   help="the colour range, the same for every frame (default: the range of the "
                        "field over the fluid of all the frames rendered)")
    p.add_argument("--size", type=int, nargs=2, default=[1280, 720], metavar=("W", "H"),
                   help="the image size in pixels (default: 1280 720)")
    p.add_argument("--output", metavar="DIR",
                   help="the FOLDER the frames are written to, made if missing (default: "
                        "<case>/frames); not a file name: each frame is <field>_<time>.png")
    p.add_argument("--no-walls", dest="walls", action="store_false",
                   help="hide the wall particles (drawn grey by default)")
    p.add_argument("--walls", dest="walls", action="store_true",
                   help="draw the wall particles grey: the default, kept for older scripts")
    p.add_argument("--video", metavar="FILE",
                   help="also write an animation of the frames, e.g. damBreak.mp4 (or .webm, "
                        ".gif), with ffmpeg, which must be on PATH (exit status 1 without it; "
                        "the frames are written all the same)")
    p.add_argument("--fps", type=float, default=10, metavar="N",
                   help="frames per second of the --video (default: 10)")
    p.set_defaults(walls=True)
    a = p.parse_args()
    if a.size[0] < BAR_STRIP + 2 * MARGIN + 16 or a.size[1] < TOP_STRIP + 2 * MARGIN + 16:
        p.error(f"--size {a.size[0]} {a.size[1]} is too small (at least "
                f"{BAR_STRIP + 2 * MARGIN + 16} x {TOP_STRIP + 2 * MARGIN + 16} pixels)")
    if a.range and not a.range[0] < a.range[1]:
        p.error(f"--range {a.range[0]:g} {a.range[1]:g}: MIN must be below MAX")
    if a.fps <= 0:
        p.error("--fps must be positive")
    return a


def main():
    a = parse_arguments()
    case = os.path.abspath(a.case)
    name = os.path.basename(case)
    pvd = os.path.join(case, name + ".pvd")
    if not os.path.isfile(pvd):  # a copied case keeps the .pvd of its first name
        found = [f for f in os.listdir(case) if f.endswith(".pvd")] if os.path.isdir(case) else []
        if len(found) != 1:
            sys.exit(f"renderCase: {pvd} does not exist (run particleGen and the solver first)")
        pvd = os.path.join(case, found[0])
    times = written_times(pvd)
    if not times:
        sys.exit(f"renderCase: {pvd} lists no time")
    if a.all or (a.video and not a.times):
        chosen = times
    elif a.times:
        chosen = []
        for t in a.times:
            nearest = min(times, key=lambda tf: abs(tf[0] - t))
            if abs(nearest[0] - t) > 1e-9 * max(1.0, abs(t)):
                print(f"renderCase: t = {t:g} s is not written; rendering the nearest, "
                      f"t = {nearest[0]:g} s")
            chosen.append(nearest)
        chosen = sorted(set(chosen))
    else:
        chosen = [times[-1]]
    output = os.path.abspath(a.output or os.path.join(case, "frames"))
    if a.output and (a.output.lower().endswith(".png") or
                     (os.path.exists(output) and not os.path.isdir(output))):
        sys.exit(f"renderCase: --output {a.output}: --output names the folder the frames go to "
                 f"(each <field>_<time>.png), not a file")
    video = os.path.abspath(a.video) if a.video else None
    if video and os.path.isdir(video):
        sys.exit(f"renderCase: --video {a.video} is a folder; it names the video file")
    ffmpeg = shutil.which("ffmpeg")
    if video and not ffmpeg:
        print(f"renderCase: ffmpeg is not on PATH: the frames will be written, but not "
              f"{a.video}", file=sys.stderr)
    os.makedirs(output, exist_ok=True)

    # The first pass: the box round every particle and surface, the colour range over the fluid.
    first = OpenDataFile(os.path.join(case, times[0][1]))
    arrays = first.PointData.keys()
    kinds = "kind" in arrays and a.field != "kind"  # fluid coloured, walls grey
    box = None
    low, high = math.inf, -math.inf
    surfaces = [OpenDataFile(os.path.join(case, s)) for s in placed_surfaces(pvd)]
    for surface in surfaces:
        surface.UpdatePipeline()
        box = merge(box, surface.GetDataInformation().GetBounds())
    for time, file in sorted(set(chosen + [times[0], times[-1]])):
        reader = first if file == times[0][1] else OpenDataFile(os.path.join(case, file))
        reader.UpdatePipeline()
        box = merge(box, reader.GetDataInformation().GetBounds())
        if (time, file) in chosen:  # not only framing the view
            names = reader.PointData.keys()
            if a.field not in names:
                sys.exit(f"renderCase: {file} has no array '{a.field}'; it has: {', '.join(names)}")
            vector = reader.PointData[a.field].GetNumberOfComponents() > 1
            if not a.range:
                fluid = select_kind(reader, FLUID_ONLY) if kinds else reader
                found = field_range(fluid, a.field)
                if found:
                    low, high = min(low, found[0]), max(high, found[1])
                if fluid is not reader:
                    Delete(fluid)
        if reader is not first:
            Delete(reader)
    if a.range:
        low, high = a.range
    elif low > high:  # no fluid in any frame
        low, high = 0.0, 1.0
    if high - low <= 1e-12 * max(1.0, abs(low), abs(high)):  # one value (at rest, say)
        high = low + (abs(low) * 1e-3 if low else 1.0)
    dx = None
    if "particleSpacing" in first.FieldData.keys():
        dx = first.FieldData["particleSpacing"].GetRange(0)[0]
    flat = box[5] - box[4] < 1e-12

    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = a.size
    white_view(view)
    pixels = place_camera(view, box, a.size, flat, case)
    point = max(1, min(15, round(0.75 * dx * pixels))) if dx else 3

    label = Text()
    label_display = Show(label, view)
    label_display.Color = [0, 0, 0]
    label_display.FontSize = 14
    label_display.WindowLocation = "Upper Left Corner"
    for surface in surfaces:  # the geometry of surface and polygon regions
        shown = Show(surface, view)
        shown.DiffuseColor = [0.6, 0.6, 0.6]
        shown.AmbientColor = [0.6, 0.6, 0.6]
        shown.Opacity = 0.3

    def draw_grey(source):
        shown = Show(source, view)
        shown.SetRepresentationType("Points")
        shown.ColorArrayName = ["POINTS", ""]  # a solid colour (ColorBy(shown, None) fails in 5.11)
        shown.AmbientColor = WALL_GREY
        shown.DiffuseColor = WALL_GREY
        shown.PointSize = point
        shown.RenderPointsAsSpheres = int(not flat)
        return shown

    # The fixed walls do not move: in 3D they are drawn from the first written time, whose
    # wall normals (pointing into the fluid) tell the walls facing away from the camera, which
    # hide the fluid, from the others. Moving walls are drawn from each frame.
    fixed_walls = []
    if a.walls and kinds and not flat:
        if "normal" in arrays:
            towards = unit([p - f for p, f in zip(view.CameraPosition, view.CameraFocalPoint)])
            facing = Calculator(Input=first)
            facing.ResultArrayName = "facingCamera"
            facing.Function = " + ".join(f"({c:.6g})*normal_{x}" for c, x in zip(towards, "XYZ"))
            walls = Threshold(Input=facing)
            walls.Scalars = ["POINTS", "kind"]
            walls.ThresholdMethod = "Between"
            walls.LowerThreshold = 0.5
            walls.UpperThreshold = 1.5
            seen = Threshold(Input=walls)
            seen.Scalars = ["POINTS", "facingCamera"]
            seen.ThresholdMethod = "Above Upper Threshold"
            seen.UpperThreshold = -1e-3
            fixed_walls = [facing, walls, seen]
            shade_by_facing(draw_grey(seen), view)
        else:
            print(f"renderCase: {times[0][1]} has no wall normals: all the walls are drawn, and "
                  f"those in front hide the fluid (--no-walls hides them)", file=sys.stderr)

    lookup = GetColorTransferFunction(a.field)
    lookup.AutomaticRescaleRangeMode = "Never"
    lookup.RescaleTransferFunction(low, high)
    bar = GetScalarBar(lookup, view)
    bar.Title = a.field
    bar.ComponentTitle = "magnitude" if vector else ""
    bar.TitleColor = [0, 0, 0]
    bar.LabelColor = [0, 0, 0]
    bar.RangeLabelFormat = "%-.4g"
    bar.Orientation = "Vertical"
    bar.WindowLocation = "Any Location"
    length = 0.6 * (a.size[1] - TOP_STRIP - 2 * MARGIN) / a.size[1]
    bar.Position = [(a.size[0] - BAR_STRIP + 24) / a.size[0],
                    (MARGIN + 0.5 * (a.size[1] - TOP_STRIP - 2 * MARGIN)) / a.size[1] - 0.5 * length]
    bar.ScalarBarLength = length
    print(f"renderCase: {len(chosen)} frame(s), {a.field}{' magnitude' if vector else ''} "
          f"coloured from {low:.6g} to {high:.6g}; the view holds x {box[0]:.6g} to {box[1]:.6g}, "
          f"y {box[2]:.6g} to {box[3]:.6g}" + ("" if flat else f", z {box[4]:.6g} to {box[5]:.6g}"))

    pngs = []
    for time, file in chosen:
        reader = OpenDataFile(os.path.join(case, file))
        made = []
        if kinds:
            fluid = select_kind(reader, FLUID_ONLY)
            made.append(fluid)
            if a.walls:
                if flat or "normal" not in arrays:
                    made.append(select_kind(reader, WALLS_ONLY))
                else:
                    made.append(select_kind(reader, MOVING_ONLY))
                draw_grey(made[-1])
        else:
            fluid = reader
        display = Show(fluid, view)
        display.SetRepresentationType("Points")
        display.PointSize = point
        display.RenderPointsAsSpheres = int(not flat)
        ColorBy(display, ("POINTS", a.field, "Magnitude") if vector else ("POINTS", a.field))
        lookup.RescaleTransferFunction(low, high)  # again: ColorBy fits a new lookup to the data
        GetOpacityTransferFunction(a.field).RescaleTransferFunction(low, high)
        display.SetScalarBarVisibility(view, True)
        label.Text = f"{name}   t = {time:g} s   colour: {a.field}"
        Render(view)
        png = os.path.join(output, f"{a.field}_{os.path.dirname(file) or file}.png")
        SaveScreenshot(png, view, ImageResolution=a.size)
        print(f"wrote {png}")
        pngs.append(png)
        for proxy in reversed(made + [reader]):
            Delete(proxy)

    if not video:
        return
    if not ffmpeg:
        sys.exit(f"renderCase: no video written: ffmpeg is not on PATH (install it, e.g. "
                 f"apt-get install ffmpeg, and run again); the {len(pngs)} frame(s) are in {output}")
    os.makedirs(os.path.dirname(video), exist_ok=True)
    with tempfile.TemporaryDirectory() as numbered:  # ffmpeg reads a numbered series
        for i, png in enumerate(pngs):
            os.symlink(png, os.path.join(numbered, f"frame_{i:05d}.png"))
        command = [ffmpeg, "-hide_banner", "-loglevel", "error", "-y", "-framerate", f"{a.fps:g}",
                   "-i", os.path.join(numbered, "frame_%05d.png")]
        if not video.lower().endswith(".gif"):  # even sizes and 4:2:0 for common players
            command += ["-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p"]
        done = subprocess.run(command + [video], capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"renderCase: ffmpeg failed (exit status {done.returncode}) writing {video}:\n"
                 f"{done.stderr.strip()}")
    print(f"wrote {video} ({len(pngs)} frame(s) at {a.fps:g} per second)")


if __name__ == "__main__":
    main()
