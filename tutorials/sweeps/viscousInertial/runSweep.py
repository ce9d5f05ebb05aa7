#!/usr/bin/python3
"""The seed paper's viscous-inertial sweep (Konidena et al., Figs. 1-5, Table I).

Every point is a copy of tutorials/shearCell with its own fluid viscosity eta_f, shear rate
gammaDot (from the Stokes number St = rho_p d^2 gammaDot / eta_f), imposed P (from the target
K_phi = J + 0.1 I^2) and interparticle friction mu_f, in cases/<name>/. The points run -jobs
at a time (default: cores / ranks per point) with a progress line and an estimate of the time
left every minute. Finished cases (postProcessing/rheology/summary.json present) are skipped;
unfinished ones resume from their latest time (startFrom latestTime). Then
bin/suspensionPost collect writes table.csv, fits.json, Table I and the figures into
results/; `bin/suspensionPost report` makes doc/results.md (doc/results.md says how).

The fluid time step of each point is the Courant limit at the plates,
0.45 h / (gammaDot gap): the fluid-particle coupling is semi-implicit and
the lubrication implicit (doc/immersedBoundary.md, doc/dem.md), so the
particles' response times do not bound it. Where the viscous number
nu dt/h^2 exceeds 10 the point runs three pressure correctors (the solver
refuses fewer there).

usage: runSweep.py [-quick | -check] [-parallel N] [-jobs J] [-strain S] [-dry-run]
"""
import argparse
import math
import re
import os
import shutil
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
root = os.environ.get("SUSPENSIONFOAM_DIR") or sys.exit("source etc/bashrc first")
template = os.path.join(root, "tutorials", "shearCell")

WATER = 1e-3                       # [Pa s]
RHO, D = 1000.0, 1e-3              # particle density and diameter (template)
ALPHA_PHI = 0.1                    # the seed's alpha_phi: K_phi = J + 0.1 I^2 = I^2 (1/St + 0.1)
# seed Table I: mu_f -> (phi_c, a_phi) of phi = phi_c (1 - a_phi K_phi^1/2); each point's cell
# must be able to dilate below that phi (PHI_MARGIN under it): shearCellSetup checks it
# (phiMin), and the point's Ly is raised where the template's reservoir is too short
TABLE_I = {0.15: (0.60, 0.62), 0.5: (0.58, 0.75), 0.8: (0.55, 0.82)}
PHI_MARGIN = 0.05   # 0.02 let the plate reach the top wall at eta_f 10, St 120 and 206.5 (session 6)
# this solver's own phi(K) on the template cell (d/h = 6, 160 spheres between plates), where
# measured: at mu_f = 0.15 the law through the steady phi of benchmarks/viscousRegime (session
# 5: 0.533 at St 10, K = 0.002; 0.514 at St 1, K = 0.011; 0.445 at St 0.1, K = 0.1, where the
# cell still dilated when the top plate reached the top wall). A packing starts at this phi:
# at the viscous points the drained dilation is Darcy-limited (the fluid must flow in through
# the porous plates, in a time ~ eta_f L^2/(k P), k the packing's permeability), and a start
# at the seed's phi 0.48 left the cell dilating, with P_bottom 1.5-1.8 P from the fluid drawn
# in, for all of 15 strain units. Where not measured (mu_f 0.5, 0.8) the seed's law scaled by
# the measured/seed ratio of phi_c at mu_f = 0.15 is the start.
SOLVER_LAW = {0.15: (0.548, 0.60)}
# The matrix (issue 10): at each viscosity eta_f / water four shear rates (St) with the
# imposed P chosen for K_phi = 0.003, 0.01, 0.03, 0.065, the seed's dense range; the three
# viscosities overlap in K at St two decades apart, which is what tests the collapse. Named
# points of the seed: K = 0.065 at St 0.65 (eta_f 1000) and St 206.5 (eta_f 10), Fig. 3;
# St 0.0125, 20 and 120, Fig. 5. Rows: (eta_f / water, St, K_phi).
K_LEVELS = (0.003, 0.01, 0.03, 0.065)
STOKES = {1000: (0.0125, 0.05, 0.2, 0.65), 100: (0.5, 2, 5, 10), 10: (20, 60, 120, 206.5)}
# the edges of the range, K_phi = 1e-3 and 0.1, at St 0.01-1, 0.3-20 and 10-300: the whole
# seed range of St (0.01-300) and of K
EDGES = [(1000, 0.01, 0.001), (1000, 1.0, 0.1), (100, 0.3, 0.001), (100, 20, 0.1),
         (10, 10, 0.001), (10, 300, 0.1)]
REFERENCE_FRICTION = 0.15
# mu_f 0.5 and 0.8 on a subset: K = 0.01 and 0.065 at each viscosity (St 1200 and 320 times
# apart at equal K between the outer two), six points per friction for phi_c, a_phi and the
# collapse alphas
FRICTION_SUBSET = [(1000, 0.05, 0.01), (1000, 0.65, 0.065), (10, 60, 0.01), (10, 206.5, 0.065),
                   (100, 2, 0.01), (100, 10, 0.065)]
FRICTION = (0.5, 0.8)
# The resolution and size check: one point per viscosity at K = 0.01, repeated at d/h = 10 and
# on the seed's cell (10 x 10.6 x 10 d, 773 mobile spheres, 7 x 7 per plate; Ly 10.5 d, a
# whole number of cells, then raised for room to dilate) at the template's d/h = 6, so that
# each variant changes one thing (at d/h = 8 the seed's cell costs about 1.5 s per step on one
# core, 36 min per point: not affordable within one session beside the matrix); in
# cases_check/, compared with the matrix's points by bin/suspensionPost report
CHECK_POINTS = [(1000, 0.05, 0.01, 0.15), (100, 2, 0.01, 0.15), (10, 60, 0.01, 0.15)]
VARIANTS = {"dh10": {"cellsPerD": 10},
            "seedCell": {"Lx": 10, "Lz": 10, "Ly": 10.5, "nMobile": 773, "plateSpheresPerSide": 7}}
TEMPLATE_CELLS_PER_D, TEMPLATE_GAP = 6, 4.6    # template d/h; its typical steady gap [d]
# -quick: four cheap points at eta_f 10 x water, I = 0.1 (K_phi = 0.01 (1/St + 0.1))
QUICK = [(10, st, 0.01 * (1 / st + 0.1), 0.15) for st in (10, 30, 100, 300)]


def full_matrix():
    """Every point of the sweep, (eta_f / water, St, K_phi, mu_f); mu_f = 0.15 first."""
    points = [(e, st, k, REFERENCE_FRICTION) for e, sts in STOKES.items() for st, k in zip(sts, K_LEVELS)]
    points += [(e, st, k, REFERENCE_FRICTION) for e, st, k in EDGES]
    points += [(e, st, k, m) for m in FRICTION for e, st, k in FRICTION_SUBSET]
    return points


def foam_set(case, entry, value, path):
    subprocess.run(["foamDictionary", "-entry", entry, "-set", str(value), path],
                   cwd=case, check=True, stdout=subprocess.DEVNULL)


def point_setup(eta_ratio, st, k_phi, strain, cells_per_d=TEMPLATE_CELLS_PER_D, gap_d=TEMPLATE_GAP):
    """eta_f, gammaDot, P, deltaT and steps of a point: gammaDot from St, the inertial number
    from K_phi = I^2 (1/St + alpha_phi) and P = rho_p (gammaDot d / I)^2; deltaT the Courant
    limit 0.45 h / (gammaDot gap) at the plates."""
    eta = eta_ratio * WATER
    gamma_dot = st * eta / (RHO * D * D)
    inertial = math.sqrt(k_phi / (1 / st + ALPHA_PHI))
    pressure = RHO * (gamma_dot * D / inertial) ** 2
    h = D / cells_per_d
    dt = 0.45 * h / (gamma_dot * gap_d * D)
    steps = int(math.ceil(strain / (gamma_dot * dt)))
    return eta, gamma_dot, pressure, dt, steps


def planned_phi(mu_f, k_phi, law=None):
    """phi = phi_c (1 - a_phi K^1/2) of the seed's Table I (law None) or of another table."""
    phi_c, a_phi = (law or TABLE_I)[mu_f]
    return phi_c * (1 - a_phi * math.sqrt(k_phi))


def starting_phi(mu_f, k_phi):
    """The phi a point's packing starts at: this solver's law where measured (SOLVER_LAW),
    elsewhere the seed's scaled by the measured/seed phi_c at the reference friction."""
    if mu_f in SOLVER_LAW:
        return planned_phi(mu_f, k_phi, SOLVER_LAW)
    ratio = SOLVER_LAW[REFERENCE_FRICTION][0] / TABLE_I[REFERENCE_FRICTION][0]
    return ratio * planned_phi(mu_f, k_phi)


def dict_value(case, key, default=None, path="system/shearCellDict"):
    """A number of the case's shearCellDict (foamDictionary); default where it is absent."""
    # PWD must be the case: OpenFOAM warns on stdout when PWD is not the cwd
    r = subprocess.run(["foamDictionary", "-entry", key, "-value", path], cwd=case,
                       capture_output=True, text=True,
                       env=dict(os.environ, PWD=os.path.abspath(case)))
    if r.returncode != 0 and default is not None:
        return default
    return float(r.stdout.split()[0])


def cell_volumes(case):
    """Lx Lz [d^2], the mobile and the plate-sphere volume inside the gap [d^3], the bottom
    plate plane yB, the plate-sphere radius, the top-wall margin and cellsPerD of the case, as
    shearCellSetup's volume arithmetic has them (applications/utilities/shearCellSetup/
    reservoir.H: phi = V_mobile/(Lx Lz gap - V_plates); the mean mobile volume from the
    spread, pi/6 d^3 (1 + 3 s^2); half of each plate's spheres lie inside the gap)."""
    get = lambda key, default=None: dict_value(case, key, default)  # noqa: E731
    n, Dp, side, s = get("nMobile"), get("plateSphereDiameter"), get("plateSpheresPerSide"), get("sizeSpread")
    return {"area": get("Lx") * get("Lz"), "Ly": get("Ly"),
            "mobile": n * math.pi / 6 * (1 + 3 * s * s), "plates": side * side * math.pi / 6 * Dp ** 3,
            "yB": get("plateOffset", Dp / 2), "rp": Dp / 2, "margin": get("topWallMargin", 0.1),
            "cells": get("cellsPerD"), "reservoir": get("reservoirHeight")}


def room_to_dilate(case, phi_min):
    """Sets phiMin in the case's shearCellDict and raises Ly and reservoirHeight together
    (the packing stays the same) until the top plate can rise far enough for phi_min, by the
    volume arithmetic of shearCellSetup (cell_volumes). Returns the Ly used."""
    path = "system/shearCellDict"
    c = cell_volumes(case)
    ly_needed = (c["mobile"] / phi_min + c["plates"]) / c["area"] + c["yB"] + c["rp"] + c["margin"]
    foam_set(case, "phiMin", f"{phi_min:.6g}", path)
    if ly_needed > c["Ly"]:
        extra = math.ceil((ly_needed - c["Ly"]) * c["cells"] - 1e-9) / c["cells"]
        foam_set(case, "Ly", f"{c['Ly'] + extra:.8g}", path)
        foam_set(case, "reservoirHeight", f"{c['reservoir'] + extra:.8g}", path)
        return c["Ly"] + extra
    return c["Ly"]


def start_packing(case, phi_start):
    """Lowers reservoirHeight (the top plate starts higher, the top wall stays) so that the
    packing starts at phi_start where the template's start is denser. Where the drained
    dilation is slow (viscous points: the fluid must flow in through the porous plates), a
    start at the template's phi 0.56 for a law's 0.48 left the cell dilating for the whole
    run (benchmarks/viscousRegime, session 3). Returns the starting phi."""
    c = cell_volumes(case)
    gap_start = (c["mobile"] / phi_start + c["plates"]) / c["area"]
    reservoir = c["Ly"] - c["rp"] - c["yB"] - gap_start
    gap_template = c["Ly"] - c["reservoir"] - c["rp"] - c["yB"]
    if reservoir < c["reservoir"]:
        foam_set(case, "reservoirHeight", f"{max(reservoir, c['margin']):.8g}", "system/shearCellDict")
        gap_template = c["Ly"] - max(reservoir, c["margin"]) - c["rp"] - c["yB"]
    return c["mobile"] / (c["area"] * gap_template - c["plates"])


def pressure_correctors(eta, dt, cells_per_d):
    """PIMPLE nCorrectors: 3 above the viscous number 10 (checkViscousNumber.H)."""
    h = D / cells_per_d
    return 3 if (eta / RHO) * dt / (h * h) > 10 else 2


def contact_time(pressure, gamma_dot, e_dry=0.97):
    """Collision time T_c and enduring-contact speed u_crit of the biegertAdaptive law for a point.

    u_crit = gammaDot d, the relative speed that shear gives neighbours: B17's
    9 St_crit rho_f nu_f/(rho_p d) grows with the viscosity (45 m/s at 1000 x water, 4500 times
    gammaDot d at St = 0.01), and the stiffness it sets, k_n = m*/sqrt(u_crit t*^5) (B17
    App. B), let the particles sink 15-25 % of d into each other under the confining pressure.
    T_c is then the shorter of 1 % of the shear time and the time whose stiffness holds a load
    of 100 P d^2 at an overlap of 1 % of d: k_n >= 100 P d^2 (0.01 d)^-3/2. The factor 100 is
    calibrated on the eta_f = 1000 x water, St = 0.1 point (benchmarks/viscousRegime): with
    T_c = 1e-4 s and u_crit = gammaDot d the largest overlap was 5.5 % of d, and it scales as
    T_c^(5/3) at a fixed load (Hertz, k_n ~ T_c^(-5/2)), so about 3e-5 s holds it near 1 %;
    t* = (m*^2/(u_crit k_n^2))^(1/5), T_c = tau0 t*/sqrt(1 - A lambda - B lambda^2) with the
    constants of B17 App. B (libdem BiegertAdaptiveDamping)."""
    A, B, C, alpha, tau0 = 0.716, 0.830, 0.744, 1.111, 3.218
    eta = math.log(e_dry) ** 2
    a2t2 = alpha * alpha * tau0 * tau0
    lam = (-C * eta / 2 + math.sqrt(C * C * eta * eta / 4 + a2t2 * eta)) / a2t2
    u_crit = gamma_dot * D
    m_eff = RHO * math.pi * D ** 3 / 12            # two mobile spheres
    k_min = 100 * pressure * D * D / (0.01 * D) ** 1.5
    t_star = (m_eff * m_eff / (u_crit * k_min * k_min)) ** 0.2
    tc_overlap = tau0 * t_star / math.sqrt(1 - A * lam - B * lam * lam)
    return min(1e-2 / gamma_dot, tc_overlap), u_crit


def variant_geometry(variant):
    """cellsPerD and the typical steady gap [d] of a variant of the template (None: the
    template): the gap scales with the mobile spheres per unit plate area."""
    o = VARIANTS.get(variant, {}) if variant else {}
    n, area = o.get("nMobile", 160), o.get("Lx", 6) * o.get("Lz", 6)
    return o.get("cellsPerD", TEMPLATE_CELLS_PER_D), TEMPLATE_GAP * (n / 160) / (area / 36)


def make_case(case, eta_ratio, st, k_phi, mu_f, strain, variant=None):
    """cases/<name>: a copy of the template set up for one point (not run); variant: a key
    of VARIANTS whose shearCellDict entries replace the template's."""
    cells_per_d, gap_d = variant_geometry(variant)
    eta, gamma_dot, pressure, dt, steps = point_setup(eta_ratio, st, k_phi, strain, cells_per_d, gap_d)
    phi_law = planned_phi(mu_f, k_phi)
    phi_planned = starting_phi(mu_f, k_phi)
    shutil.copytree(template, case, ignore=shutil.ignore_patterns("log.*", "processor*", "postProcessing"))
    subprocess.run(["./Allclean"], cwd=case, check=True, stdout=subprocess.DEVNULL)
    foam_set(case, "nu", eta / RHO, "constant/transportProperties")
    foam_set(case, "gammaDot", gamma_dot, "system/shearCellDict")
    foam_set(case, "P", f"{pressure:.8g}", "system/shearCellDict")
    for key, value in (VARIANTS[variant] if variant else {}).items():
        foam_set(case, key, value, "system/shearCellDict")
    phi_min = min(phi_law, phi_planned) - PHI_MARGIN
    ly = room_to_dilate(case, phi_min)
    phi_start = start_packing(case, phi_planned)
    print(f"    phiMin {phi_min:.3f}: Ly = {ly:g} d; packing starts at phi {phi_start:.3f}")
    # the plates and packing first: suspensionProperties includes shearCellGroups
    with open(os.path.join(case, "log.shearCellSetup"), "w") as log:
        subprocess.run(["shearCellSetup"], cwd=case, check=True, stdout=log, stderr=subprocess.STDOUT)
    tc, u_crit = contact_time(pressure, gamma_dot)
    print(f"    contacts: Tc = {tc:.3g} s, uCrit = {u_crit:.3g} m/s")
    foam_set(case, "contactLaw/damping/Tc", f"{tc:.6g}", "constant/suspensionProperties")
    foam_set(case, "contactLaw/damping/uCrit", f"{u_crit:.6g}", "constant/suspensionProperties")
    foam_set(case, "shearCell/gammaDot", gamma_dot, "constant/suspensionProperties")
    foam_set(case, "contactLaw/tangential/mu", mu_f, "constant/suspensionProperties")
    # the lubrication solve of a viscous packing: block Gauss-Seidel takes half the iterations
    # of block Jacobi (about a third less DEM time at eta_f = 1000 x water; the same at St 10)
    foam_set(case, "dem/implicitPreconditioner", "gaussSeidel", "constant/suspensionProperties")
    foam_set(case, "deltaT", f"{dt:.6g}", "system/controlDict")
    foam_set(case, "PIMPLE/nCorrectors", pressure_correctors(eta, dt, cells_per_d), "system/fvSolution")
    foam_set(case, "endTime", f"{steps * dt:.8g}", "system/controlDict")
    foam_set(case, "writeInterval", max(1, steps // 4), "system/controlDict")
    return phi_start


def case_name(eta_ratio, st, mu_f):
    return f"eta{eta_ratio:g}_St{st:g}_mu{mu_f:g}"


def is_finished(case):
    return os.path.isfile(os.path.join(case, "postProcessing", "rheology", "summary.json"))


def latest_logged_time(case):
    """The last 'Time = ' of the point's solver log (0 where there is none yet)."""
    log = os.path.join(case, "log.suspensionFoam")
    try:
        with open(log, "rb") as f:
            f.seek(0, os.SEEK_END)
            f.seek(max(0, f.tell() - 65536))
            tail = f.read().decode("utf-8", "replace")
    except OSError:
        return 0.0
    times = re.findall(r"^Time = ([0-9.eE+-]+)", tail, re.M)
    return float(times[-1]) if times else 0.0


def hms(seconds):
    m = int(round(seconds / 60))
    return f"{m // 60} h {m % 60:02d} min" if m >= 60 else f"{m} min"


class Point:
    """One point of the matrix, its case directory and, while it runs, its process."""

    def __init__(self, cases, eta_ratio, st, k_phi, mu_f, strain, variant=None):
        self.key, self.variant = (eta_ratio, st, k_phi, mu_f), variant
        self.name = case_name(eta_ratio, st, mu_f) + (f"_{variant}" if variant else "")
        self.case = os.path.join(cases, self.name)
        self.eta, self.gamma_dot, self.pressure, self.dt, self.steps = point_setup(
            eta_ratio, st, k_phi, strain, *variant_geometry(variant))
        self.end_time = self.steps * self.dt
        self.process = None

    def describe(self, strain):
        eta_ratio, st, k_phi, mu_f = self.key
        return (f"{self.name}: eta_f = {self.eta:g} Pa s, gammaDot = {self.gamma_dot:g} 1/s, "
                f"P = {self.pressure:.4g} Pa, dt = {self.dt:.3g} s, {self.steps} steps for {strain:g} "
                f"strain units; K_phi = {k_phi:.3g}, phi of the seed's law {planned_phi(mu_f, k_phi):.3f}")

    def start(self, strain, ranks):
        """Sets the case up (or prepares its resumption) and starts its Allrun in the
        background, output to log.Allrun."""
        if not os.path.isdir(self.case):
            # built under a temporary name: a set-up that fails leaves no half case to 'resume'
            partial = self.case + ".setup"
            shutil.rmtree(partial, ignore_errors=True)
            make_case(partial, *self.key, strain, self.variant)
            os.rename(partial, self.case)
        else:
            print(f"    {self.name}: resuming from the latest time")
            log = os.path.join(self.case, "log.suspensionFoam")
            if os.path.exists(log):
                os.replace(log, log + ".previous")
        cmd = ["./Allrun"] + (["-parallel", str(ranks)] if ranks > 1 else [])
        self.log = open(os.path.join(self.case, "log.Allrun"), "a")
        self.process = subprocess.Popen(cmd, cwd=self.case, stdout=self.log, stderr=subprocess.STDOUT)
        self.wall_start = time.time()
        self.baseline = None                # (logged time, wall time) first seen

    def remaining_steps(self):
        t = latest_logged_time(self.case) if self.process else 0.0
        return max(0.0, (self.end_time - t) / self.dt)

    def seconds_per_step(self):
        """Wall seconds per fluid step of this run so far (None before the first steps)."""
        t, now = latest_logged_time(self.case), time.time()
        if self.baseline is None:
            if t > 0:
                self.baseline = (t, now)
            return None
        done = (t - self.baseline[0]) / self.dt
        return (now - self.baseline[1]) / done if done >= 5 else None


def run_matrix(points, args):
    """Runs the unfinished points, args.jobs at a time, with a progress line every minute."""
    pending = [p for p in points if not is_finished(p.case)]
    for p in points:
        if is_finished(p.case):
            print(f"    {p.name}: finished, skipped")
    running, failed, rates = [], [], []
    guess = 1.5 * args.parallel ** -0.8            # s per step of the template cell, 1 rank, 2 jobs
    last_report = 0.0
    while pending or running:
        while pending and len(running) < args.jobs:
            p = pending.pop(0)
            print(p.describe(args.strain), flush=True)
            try:
                p.start(args.strain, args.parallel)
            except subprocess.CalledProcessError as e:
                failed.append(p.name)
                print(f"    FAILED to set up {p.name}: {e}", file=sys.stderr)
                continue
            running.append(p)
        time.sleep(5)
        for p in [p for p in running if p.process.poll() is not None]:
            running.remove(p)
            p.log.close()
            rate = p.seconds_per_step()
            if rate:
                rates.append(rate)
            ok = p.process.returncode == 0 and is_finished(p.case)
            print(f"    {p.name}: {'finished' if ok else 'FAILED'} after {hms(time.time() - p.wall_start)}"
                  + ("" if ok else f" (exit {p.process.returncode}; see {p.case}/log.*)"), flush=True)
            if not ok:
                failed.append(p.name)
        if time.time() - last_report >= 60 or not (pending or running):
            last_report = time.time()
            live = [r for r in (p.seconds_per_step() for p in running) if r]
            rate = sum(rates + live) / len(rates + live) if rates + live else guess
            left = sum(p.remaining_steps() for p in running) + sum(p.steps for p in pending)
            done = sum(is_finished(p.case) for p in points)
            status = ", ".join(f"{p.name} {100 * (1 - p.remaining_steps() / p.steps):.0f} %" for p in running)
            print(f"[{time.strftime('%H:%M')}] {done}/{len(points)} finished; running: {status or '-'}; "
                  f"about {hms(left * rate / max(1, args.jobs))} left ({rate:.2f} s per step)", flush=True)
    return failed


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-quick", action="store_true", help="four cheap points (St 10-300, mu_f 0.15)")
    ap.add_argument("-parallel", type=int, default=1, metavar="N", help="ranks per point (1)")
    ap.add_argument("-jobs", type=int, default=None, metavar="J",
                    help="points at a time (default: cores / ranks per point)")
    ap.add_argument("-strain", type=float, default=12.0, help="strain units per point (12)")
    ap.add_argument("-check", action="store_true",
                    help="the resolution and size check (d/h = 10; the seed's cell) in cases_check/")
    ap.add_argument("-dry-run", action="store_true", help="list the points and their cost only")
    args = ap.parse_args()
    # (-parallel 0 divided by zero below; -jobs 0 started nothing and waited)
    if args.parallel < 1:
        ap.error(f"-parallel {args.parallel}: needs at least 1 rank")
    if args.jobs is not None and args.jobs < 1:
        ap.error(f"-jobs {args.jobs}: needs at least 1 point at a time")
    if not (math.isfinite(args.strain) and args.strain > 0):
        ap.error(f"-strain {args.strain:g}: needs a number of strain units > 0")
    if args.jobs is None:
        args.jobs = max(1, (os.cpu_count() or 1) // args.parallel)

    cases = os.path.join(here, "cases_check" if args.check else "cases")
    if args.check:
        points = [Point(cases, *row, args.strain, v) for v in VARIANTS for row in CHECK_POINTS]
    else:
        points = [Point(cases, *row, args.strain) for row in (QUICK if args.quick else full_matrix())]
    if args.dry_run:
        for p in points:
            print(p.describe(args.strain))
        total = sum(p.steps for p in points)
        print(f"{len(points)} points, {total} fluid steps")
        return 0
    os.makedirs(cases, exist_ok=True)
    failed = run_matrix(points, args)
    out = os.path.join(here, "results", "check") if args.check else os.path.join(here, "results")
    post = subprocess.run([os.path.join(root, "bin", "suspensionPost"), "collect", cases, "-o", out])
    if failed:
        print(f"failed points: {' '.join(failed)}", file=sys.stderr)
    return 1 if failed or post.returncode != 0 else 0


if __name__ == "__main__":
    sys.exit(main())
