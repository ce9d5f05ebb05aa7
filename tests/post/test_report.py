"""post.report: `suspensionPost report` on a synthetic sweep (issue 10).

A synthetic sweep (synth: 3 viscosities x 5 points at mu_f 0.15, with rheology.dat), one extra
point at the seed's Fig. 5 St = 20, solver logs with known ClockTime and cell counts, and a
cases_check/ with one point at d/h 10 whose phi is the matrix point's + 0.003. Asserts:
* exit 0; results.json and results.md written; the cost is the sum of the logs' ClockTime, the
  largest overlap the '(run: Y)' of the log's last overlap line;
* the check's dphi is 0.003 (to 1e-12), its dmu 0;
* Table I's phi_c (alpha_phi fitted) on the page is the JSON's value, formatted;
* Fig. 5 holds the St = 20 point with its PNG;
* the page is a function of results.json alone: `--results` re-renders it byte for byte, and a
  changed phi_c in the JSON changes the page (no number is typed in).
"""
import json
import os
import shutil
import tempfile
import unittest

import postutil
import synth
from rheology import fits


def write_logs(casedir, clock, cells):
    with open(os.path.join(casedir, "log.suspensionFoam"), "w") as f:
        f.write("Time = 0.1\nparticleSuspension: largest overlap/d 0.002 (run: 0.003), coupling explicit\n"
                "ExecutionTime = 1 s  ClockTime = 1 s\n"
                "Time = 0.2\nparticleSuspension: largest overlap/d 0.001 (run: 0.004), coupling explicit\n"
                f"ExecutionTime = {clock - 1} s  ClockTime = {clock} s\nEnd\n")
    with open(os.path.join(casedir, "log.blockMesh"), "w") as f:
        f.write(f"Mesh stats\n    nPoints: 10\n    nCells: {cells}\n")


class Report(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="post_report_")
        sweep = os.path.join(cls.tmp, "sweep")
        cases = os.path.join(sweep, "cases")
        pts = synth.make_points(n_per_eta=5, seed=5)
        cls.names = synth.write_sweep(cases, pts, with_dat=True)
        eta = 0.01
        params = {"eta_f": eta, "rho_f": 1000.0, "rho_p": 1000.0, "d": 1e-3,
                  "gammaDot": 20 * eta / (1000.0 * 1e-6), "P_imposed": 2000.0, "mu_f": 0.15,
                  "e_dry": 0.97, "alpha_phi": 0.1}
        q = {"phi": (0.55, 0.001), "mu": (0.4, 0.01), "P": (2000.0, 0.0), "St": (20.0, 0.0)}
        synth.write_case(cases, "st20", params, q, dat={"0": synth.time_series(params, 0.55, 2000.0)})
        cls.names.append("st20")
        for n in cls.names:
            write_logs(os.path.join(cases, n), 100, 5000)
        check = os.path.join(sweep, "cases_check")
        base = os.path.join(cases, cls.names[0])
        shutil.copytree(base, os.path.join(check, cls.names[0] + "_dh10"))
        spath = os.path.join(check, cls.names[0] + "_dh10", "postProcessing", "rheology", "summary.json")
        with open(spath) as f:
            s = json.load(f)
        cls.phi0 = s["quantities"]["phi"]["mean"]
        s["quantities"]["phi"]["mean"] = cls.phi0 + 0.003
        with open(spath, "w") as f:
            json.dump(s, f)
        write_logs(os.path.join(check, cls.names[0] + "_dh10"), 700, 27000)
        cls.doc = os.path.join(cls.tmp, "doc")
        cls.proc = postutil.run_cli("report", sweep, "-o", cls.doc, "--no-render")
        cls.json = os.path.join(cls.doc, "results", "results.json")
        cls.page = os.path.join(cls.doc, "results.md")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def results(self):
        with open(self.json) as f:
            return json.load(f)

    def test_runs_and_writes(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)
        self.assertTrue(os.path.isfile(self.json))
        self.assertTrue(os.path.isfile(self.page))

    def test_cost_is_the_logs(self):
        R = self.results()
        self.assertEqual(R["cost"]["matrixWallSeconds"], 100.0 * len(self.names))
        self.assertEqual(R["cost"]["checkWallSeconds"], 700.0)
        self.assertEqual(R["cost"]["points"], len(self.names) + 1)
        self.assertEqual({p["maxOverlapOverD"] for p in R["points"]}, {0.004})

    def test_check_difference(self):
        (row,) = self.results()["check"]
        self.assertEqual(row["variant"], "dh10")
        self.assertEqual(row["cells"], 27000)
        self.assertAlmostEqual(row["dphi"], 0.003, delta=1e-12)
        self.assertEqual(row["dmu"], 0.0)

    def test_page_quotes_the_json(self):
        R = self.results()
        pf = R["fits"]["groups"][0]["phi_Kphi_fitted"]
        with open(self.page, encoding="utf-8") as f:
            text = f.read()
        self.assertIn(fits.fmt_pm(pf["phi_c"], pf["phi_c_se"]), text)

    def test_fig5_point(self):
        f5 = self.results()["fig5"]
        self.assertEqual([p["St"] for p in f5["points"]], [20])
        self.assertTrue(os.path.getsize(os.path.join(self.doc, "results", f5["png"])) > 10000)

    def test_page_is_a_function_of_the_json(self):
        with open(self.page, encoding="utf-8") as f:
            text = f.read()
        again = os.path.join(self.tmp, "again")
        os.makedirs(again)
        r = postutil.run_cli("report", "--results", self.json, "-o", again)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(again, "results.md"), encoding="utf-8") as f:
            self.assertEqual(f.read(), text)
        R = self.results()
        R["fits"]["groups"][0]["phi_Kphi_fitted"]["phi_c"] = 0.123456
        R["fits"]["groups"][0]["phi_Kphi_fitted"]["phi_c_se"] = 0.0001
        hacked = os.path.join(self.tmp, "hacked.json")
        with open(hacked, "w") as f:
            json.dump(R, f)
        r = postutil.run_cli("report", "--results", hacked, "-o", again)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(again, "results.md"), encoding="utf-8") as f:
            self.assertIn(fits.fmt_pm(0.123456, 0.0001), f.read())


if __name__ == "__main__":
    unittest.main()
