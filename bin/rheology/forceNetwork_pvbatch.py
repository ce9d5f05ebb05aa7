"""Force-network snapshots in the manner of the seed's Fig. 3 (ParaView batch script).

Usage::

    xvfb-run -a pvbatch bin/rheology/forceNetwork_pvbatch.py CONTACTS_XDMF OUTPUT_PREFIX \\
        [--time T] [--title TEXT] [--size PX]

(plain ``pvbatch`` aborts without an X display; the Python wrapper
``rheology.network.render_force_network`` adds ``xvfb-run -a`` when ``$DISPLAY`` is unset).

Input: ``postProcessing/contacts.xdmf`` (+ ``contacts.h5``) of ContactNetworkWriter
(doc/particleIO.md): a temporal collection, each step a Polyline grid of 2-point lines between
the centres of the two particles of a pair, cell data ``normalForce``, ``tangentialForce``,
``lubricationForce`` (magnitudes, N), ``state`` (0 rolling/stuck, 1 sliding), ``idA``, ``idB``.
The writer also lists pairs that are only within the lubrication range (``normalForce`` = 0,
``tangentialForce`` = 0, ``state`` = 0); they are not contacts and are never drawn.

One snapshot is used: the last time step, or the one nearest ``--time``.

Definitions (the seed: "normalized by the mean total contact force recorded for the
respective snapshot"):

* contacts: the lines with ``normalForce`` > 0;
* mean total contact force ``<|F|>`` = mean over the contacts of
  ``|F_n + F_t| = sqrt(F_n^2 + F_t^2)`` (the normal and tangential parts are orthogonal, so
  this is the magnitude of the total contact force of the pair; lubrication is not included);
* the plotted quantity is ``x = F_t / <|F|>`` per line;
* tangential network (Fig. 3 a, d): all lines with ``tangentialForce`` > 0;
  rolling (b, e): those of them with ``state`` == 0; sliding (c, f): those with ``state`` == 1.

Output (PREFIX may contain a directory; it is created):

* ``PREFIX_tangential.png``, ``PREFIX_rolling.png``, ``PREFIX_sliding.png``: the lines drawn as
  tubes whose colour and radius both scale with ``x``; one colour range ``[0, max x]`` (max over
  the whole tangential network of the snapshot) and one radius law shared by the three images,
  so rolling and sliding magnitudes compare; colour bar "|F_t| / <|F|>"; camera along the
  vorticity direction (z, parallel projection) with shear x to the right and gradient y up,
  the same for the three images; white background; SIZE x SIZE px (default 1000).
* ``PREFIX_network.json``: time, step index, counts (lines in the file, contacts, tangential,
  rolling, sliding), mean total contact force, mean and max of ``x`` for rolling, sliding and
  all tangential lines, the colour range, the tube radius law and the particle diameter
  estimate used for it.

Exit status: 0 on success, 2 when the file is missing, empty, has no time step or its snapshot
has no contact (the message names the file), 1 on other errors.
"""

import argparse
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

FORMAT = "suspensionFoam.forceNetwork"
VERSION = 1

# tube radius law, in units of the particle-diameter estimate d:
#   r = d * (R_MIN + R_SPAN * min(x / x_max, 1))
R_MIN = 0.012
R_SPAN = 0.10

# colour-bar label: the quantity is |F_t| / <|F|>, but VTK 9.2 text rendering takes '|' as a
# column separator and drops it (and mathtext with \vert aborts pvbatch), so it is written
# without the bars; the header line says the forces are magnitudes
COLOR_LABEL = "|F_t| / <|F|>"
BAR_TITLE = "F_t / <F>"


def fail(msg, code=2):
    sys.stderr.write("forceNetwork_pvbatch: error: %s\n" % msg)
    sys.stderr.flush()
    sys.exit(code)


def precheck(path):
    """Clear errors before ParaView sees the file; return the list of step times."""
    if not os.path.isfile(path):
        fail("%s: no such file" % path)
    if os.path.getsize(path) == 0:
        fail("%s: empty file" % path)
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        fail("%s: not valid XML (%s)" % (path, e))
    times = []
    for grid in root.iter("Grid"):
        if grid.get("GridType") == "Uniform":
            t = grid.find("Time")
            times.append(float(t.get("Value")) if t is not None else float("nan"))
    if not times:
        fail("%s: no time step (no Uniform grid) in the file" % path)
    h5 = set()
    for item in root.iter("DataItem"):
        if (item.get("Format") or "").upper() == "HDF" and item.text:
            h5.add(item.text.strip().split(":")[0])
    for name in sorted(h5):
        p = name if os.path.isabs(name) else os.path.join(os.path.dirname(os.path.abspath(path)), name)
        if not os.path.isfile(p):
            fail("%s: its HDF5 file %s is missing" % (path, p))
    return times


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="forceNetwork_pvbatch.py",
                                 description="Fig. 3 force-network snapshots from contacts.xdmf")
    ap.add_argument("contacts_xdmf")
    ap.add_argument("prefix")
    ap.add_argument("--time", type=float, default=None,
                    help="use the step nearest this time (default: the last step)")
    ap.add_argument("--title", default=None, help="text at the top of each image")
    ap.add_argument("--size", type=int, default=1000, help="image width = height in px")
    return ap.parse_args(argv)


def cell_array(data, name):
    from vtk.util import numpy_support as ns
    arr = data.GetCellData().GetArray(name)
    if arr is None:
        fail("cell array '%s' missing" % name)
    return ns.vtk_to_numpy(arr).astype(float)


def stats(x):
    if x.size == 0:
        return {"count": 0, "mean": None, "max": None}
    return {"count": int(x.size), "mean": float(x.mean()), "max": float(x.max())}


def main(argv):
    args = parse_args(argv)
    path = os.path.abspath(args.contacts_xdmf)
    xml_times = precheck(path)

    import numpy as np
    from vtk.util import numpy_support as ns
    import paraview.simple as pv
    from paraview import servermanager

    reader = pv.XDMFReader(FileNames=[path])
    reader.CellArrayStatus = ["normalForce", "tangentialForce", "lubricationForce", "state",
                              "idA", "idB"]
    times = list(reader.TimestepValues) if reader.TimestepValues else []
    if not times:
        times = [t for t in xml_times if not math.isnan(t)] or [0.0]
    if args.time is None:
        step = len(times) - 1
    else:
        step = int(np.argmin([abs(t - args.time) for t in times]))
    time = float(times[step])

    scene = pv.GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = time
    reader.UpdatePipeline(time)

    # merge to one unstructured grid (the reader may hand out a multiblock)
    merged = pv.MergeBlocks(Input=reader)
    merged.UpdatePipeline(time)
    data = servermanager.Fetch(merged)
    n_lines = data.GetNumberOfCells()
    if n_lines == 0:
        fail("%s: no contact line at time %g (step %d)" % (path, time, step))
    fn = cell_array(data, "normalForce")
    ft = cell_array(data, "tangentialForce")
    state = cell_array(data, "state")

    contact = fn > 0
    if not contact.any():
        fail("%s: no contact with normalForce > 0 at time %g (step %d)" % (path, time, step))
    f_mean = float(np.mean(np.sqrt(fn[contact] ** 2 + ft[contact] ** 2)))
    x = ft / f_mean
    tang = ft > 0
    roll = tang & (state < 0.5)
    slide = tang & (state >= 0.5)
    x_max = float(x[tang].max()) if tang.any() else 1.0
    if x_max <= 0:
        x_max = 1.0

    # particle diameter estimate for the tube radius: median centre distance of contacts
    pts = ns.vtk_to_numpy(data.GetPoints().GetData()).astype(float)
    lengths = []
    for i in np.flatnonzero(contact):
        ids = data.GetCell(int(i)).GetPointIds()
        if ids.GetNumberOfIds() >= 2:
            a, b = pts[ids.GetId(0)], pts[ids.GetId(ids.GetNumberOfIds() - 1)]
            lengths.append(float(np.linalg.norm(a - b)))
    lengths = np.array([v for v in lengths if v > 0])
    b = data.GetBounds()
    extent = max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
    d_est = float(np.median(lengths)) if lengths.size else 0.05 * extent
    if not d_est > 0:
        d_est = 1.0

    # ---- pipeline: normalised force, cell -> point (each line has its own two points),
    # ---- radius array, then one threshold chain per image
    norm = pv.Calculator(Input=merged)
    norm.AttributeType = "Cell Data"
    norm.ResultArrayName = "FtNorm"
    norm.Function = "tangentialForce/%.17g" % f_mean

    rad = pv.Calculator(Input=norm)
    rad.AttributeType = "Cell Data"
    rad.ResultArrayName = "tubeRadius"
    rad.Function = "%.17g*(%.17g+%.17g*min(FtNorm/%.17g,1))" % (d_est, R_MIN, R_SPAN, x_max)

    # F_t > 0: threshold just above 0 (F_t / <F> of a real contact is far above 1e-300)
    tang_f = pv.Threshold(Input=rad)
    tang_f.Scalars = ["CELLS", "FtNorm"]
    tang_f.LowerThreshold = 1e-300
    tang_f.UpperThreshold = 1e300
    tang_f.ThresholdMethod = "Between"

    def by_state(lo, hi):
        t = pv.Threshold(Input=tang_f)
        t.Scalars = ["CELLS", "state"]
        t.LowerThreshold = lo
        t.UpperThreshold = hi
        t.ThresholdMethod = "Between"
        return t

    subsets = [
        ("tangential", tang_f, int(tang.sum()), "tangential contact forces"),
        ("rolling", by_state(-0.5, 0.5), int(roll.sum()), "rolling contacts (state 0)"),
        ("sliding", by_state(0.5, 1.5), int(slide.sum()), "sliding contacts (state 1)"),
    ]

    view = pv.CreateView("RenderView")
    view.ViewSize = [args.size, args.size]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.Background = [1.0, 1.0, 1.0]
    view.OrientationAxesVisibility = 1
    try:
        view.OrientationAxesLabelColor = [0.0, 0.0, 0.0]
    except AttributeError:
        pass
    view.ViewTime = time

    lut = pv.GetColorTransferFunction("FtNorm")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lut.RescaleTransferFunction(0.0, x_max)
    lut.AutomaticRescaleRangeMode = "Never"
    pv.GetOpacityTransferFunction("FtNorm").RescaleTransferFunction(0.0, x_max)

    # fixed camera from the bounds of all lines in the snapshot (same for the three images)
    cx, cy, cz = 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])
    half = 0.5 * max(b[1] - b[0], b[3] - b[2]) + 2 * R_MIN * d_est + R_SPAN * d_est

    title_text = args.title if args.title else os.path.basename(path)
    outputs = {}
    os.makedirs(os.path.dirname(os.path.abspath(args.prefix)) or ".", exist_ok=True)
    for name, src, count, label in subsets:
        pv.SetActiveView(view)
        surf = pv.ExtractSurface(Input=src)
        p2p = pv.CellDatatoPointData(Input=surf)
        p2p.PassCellData = 1
        tube = pv.Tube(Input=p2p)
        tube.Scalars = ["POINTS", "tubeRadius"]
        tube.VaryRadius = "By Absolute Scalar"
        tube.Radius = R_MIN * d_est
        tube.NumberofSides = 12
        tube.Capping = 1
        disp = pv.Show(tube, view)
        pv.ColorBy(disp, ("POINTS", "FtNorm"))
        disp.LookupTable = lut
        # ColorBy rescales to the data of this subset: restore the shared range
        lut.AutomaticRescaleRangeMode = "Never"
        lut.RescaleTransferFunction(0.0, x_max)
        pv.GetOpacityTransferFunction("FtNorm").RescaleTransferFunction(0.0, x_max)
        disp.Specular = 0.2
        disp.SetScalarBarVisibility(view, True)
        bar = pv.GetScalarBar(lut, view)
        bar.Title = BAR_TITLE
        bar.ComponentTitle = ""
        bar.TitleColor = [0.0, 0.0, 0.0]
        bar.LabelColor = [0.0, 0.0, 0.0]
        bar.TitleFontSize = 20
        bar.LabelFontSize = 16
        bar.TitleBold = 1
        bar.WindowLocation = "Any Location"
        bar.Orientation = "Vertical"
        bar.Position = [0.88, 0.25]
        bar.ScalarBarLength = 0.5
        bar.RangeLabelFormat = "%-#6.3g"
        bar.DrawTickMarks = 1

        txt = pv.Text(Text="%s\n%s: %d of %d contacts, t = %.4g s\n"
                      "F_t, F: force magnitudes; mean total contact force <F> = %.3e N"
                      % (title_text, label, count, int(contact.sum()), time, f_mean))
        tdisp = pv.Show(txt, view)
        tdisp.Color = [0.0, 0.0, 0.0]
        tdisp.FontSize = 18
        tdisp.WindowLocation = "Upper Center"

        # the first Render of a view resets the camera: render once, then place the camera
        pv.Render(view)
        # shift the focal point right so that the network sits left of the colour bar
        fx = cx + 0.12 * 1.12 * half
        view.CameraParallelProjection = 1
        view.CameraFocalPoint = [fx, cy, cz]
        view.CameraPosition = [fx, cy, cz + 10.0 * max(extent, d_est)]
        view.CameraViewUp = [0.0, 1.0, 0.0]
        view.CameraParallelScale = 1.12 * half
        pv.Render(view)
        png = "%s_%s.png" % (args.prefix, name)
        # no OverrideColorPalette: with it, the second screenshot aborts pvbatch 5.11 under Xvfb
        # (GLXBadContext); the background is set on the view instead
        pv.SaveScreenshot(png, view, ImageResolution=[args.size, args.size],
                          TransparentBackground=0)
        outputs[name] = os.path.abspath(png)
        pv.Hide(tube, view)
        pv.Hide(txt, view)
        pv.Delete(txt)

    # delete the view before the interpreter exits: left to finalisation, pvbatch 5.11 under
    # Xvfb dies with "GLXBadContext" (exit 1) after all files are written
    pv.Delete(view)
    del view

    result = {
        "format": FORMAT,
        "version": VERSION,
        "file": path,
        "time": time,
        "step": step,
        "n_steps": len(times),
        "n_lines": int(n_lines),
        "n_contacts": int(contact.sum()),
        "n_tangential": int(tang.sum()),
        "n_rolling": int(roll.sum()),
        "n_sliding": int(slide.sum()),
        "mean_total_force": f_mean,
        "mean_total_force_definition": "mean over normalForce > 0 of sqrt(F_n^2 + F_t^2), N",
        "tangential": stats(x[tang]),
        "rolling": stats(x[roll]),
        "sliding": stats(x[slide]),
        "color_range": [0.0, x_max],
        "color_quantity": "tangentialForce / mean_total_force",
        "color_label": COLOR_LABEL,
        "diameter_estimate": d_est,
        "tube_radius": "d*(%g + %g*min(x/x_max, 1))" % (R_MIN, R_SPAN),
        "images": outputs,
    }
    with open(args.prefix + "_network.json", "w") as f:
        json.dump(result, f, indent=2)
        f.write("\n")
    return 0


if __name__ == "__main__":
    try:
        code = main(sys.argv[1:])
    except SystemExit:
        raise
    except Exception as e:  # noqa: BLE001 - a clear message and a non-zero exit
        import traceback
        traceback.print_exc()
        fail("%s" % e, code=1)
    sys.exit(code)
