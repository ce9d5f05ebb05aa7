"""Force-network snapshots (seed Fig. 3) from ``postProcessing/contacts.xdmf``.

``render_force_network`` runs the ParaView batch script ``forceNetwork_pvbatch.py`` (next to
this module; its docstring defines the normalisation and the images) with ``pvbatch``, under
``xvfb-run -a`` when ``$DISPLAY`` is unset, and returns the numbers it wrote to
``PREFIX_network.json``.
"""

import json
import os
import shutil
import subprocess

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "forceNetwork_pvbatch.py")
INSTALL_HINT = "run etc/installDependencies (packages paraview, xvfb)"


def pvbatch_command():
    """The command prefix: ``[xvfb-run, -a, pvbatch]`` without a display, else ``[pvbatch]``."""
    pvbatch = shutil.which("pvbatch")
    if pvbatch is None:
        raise RuntimeError("pvbatch not found; " + INSTALL_HINT)
    if os.environ.get("DISPLAY"):
        return [pvbatch]
    xvfb = shutil.which("xvfb-run")
    if xvfb is None:
        raise RuntimeError("xvfb-run not found and $DISPLAY is unset (plain pvbatch needs a "
                           "display); " + INSTALL_HINT)
    # a 24-bit screen for GLX (xvfb-run's default is 640x480x8)
    return [xvfb, "-a", "-s", "-screen 0 1280x1280x24", pvbatch]


def render_force_network(contacts_xdmf, prefix, time=None, title=None, timeout=900):
    """Render PREFIX_{tangential,rolling,sliding}.png of one snapshot; return the json dict.

    Raises RuntimeError naming the file and the last lines of pvbatch's stderr when the
    script fails, and when pvbatch (or xvfb-run without a display) is not installed.
    """
    cmd = pvbatch_command() + [SCRIPT, str(contacts_xdmf), str(prefix)]
    if time is not None:
        cmd += ["--time", repr(float(time))]
    if title is not None:
        cmd += ["--title", str(title)]
    attempts = 3
    for attempt in range(1, attempts + 1):
        try:
            proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                  universal_newlines=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            raise RuntimeError("%s: pvbatch did not finish within %d s" % (contacts_xdmf, timeout))
        # pvbatch 5.11 under Xvfb now and then aborts (SIGABRT, exit 134, in
        # vtkXOpenGLRenderWindow::CreateAWindow; on a loaded machine also while Xvfb starts):
        # retried. Exit 2 is the script's own input error: not retried.
        if proc.returncode in (0, 2):
            break
    json_path = str(prefix) + "_network.json"
    if proc.returncode != 0:
        tail = "\n".join((proc.stderr or proc.stdout or "").strip().splitlines()[-8:])
        raise RuntimeError("%s: force-network rendering failed (pvbatch exit %d, %d attempt(s)):\n%s"
                           % (contacts_xdmf, proc.returncode, attempt, tail))
    if not os.path.isfile(json_path):
        raise RuntimeError("%s: pvbatch exited 0 but wrote no %s" % (contacts_xdmf, json_path))
    with open(json_path) as f:
        return json.load(f)
