"""post.table: collect round trip on synthetic summary.json files (library and CLI), and the
rheology.dat reader (restarts, unknown columns, a half-written last line, stale rows left
by an earlier run of the case)."""
import csv
import json
import math
import os
import tempfile
import unittest
import warnings

import numpy as np

import postutil
import synth
from rheology import io, table


class CollectRoundTrip(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="postTable")
        root = cls.tmp.name
        cls.sweepA = os.path.join(root, "sweepA")
        cls.sweepB = os.path.join(root, "nested", "sweepB")
        cls.pA = synth.make_points(seed=1)
        cls.pB = synth.make_points(seed=5)
        cls.namesA = synth.write_sweep(cls.sweepA, cls.pA, mu_f=0.15)
        cls.namesB = synth.write_sweep(cls.sweepB, cls.pB, mu_f=0.5)
        # one case with an extra (unknown) quantity and a bare-number quantity
        path = os.path.join(cls.sweepA, cls.namesA[0], io.SUMMARY_RELPATH)
        with open(path) as f:
            obj = json.load(f)
        obj["quantities"]["myExtra"] = {"mean": 42.0, "stderr": 0.5}
        obj["quantities"]["gap"] = 1.25e-5
        with open(path, "w") as f:
            json.dump(obj, f)
        # a decoy: a summary.json outside postProcessing/rheology is ignored
        os.makedirs(os.path.join(root, "sweepA", "notACase"), exist_ok=True)
        with open(os.path.join(root, "sweepA", "notACase", "summary.json"), "w") as f:
            f.write("{}")
        cls.out = os.path.join(root, "out")
        cls.proc = postutil.run_cli("collect", cls.sweepA, cls.sweepB, "-o", cls.out,
                                    "--no-plots")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_find_summaries(self):
        found = io.find_summaries([self.sweepA, self.sweepB])
        self.assertEqual(len(found), len(self.namesA) + len(self.namesB))
        self.assertTrue(all(p.endswith(os.path.join("postProcessing", "rheology",
                                                    "summary.json")) for p in found))

    def test_cli_exit_and_outputs(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)
        for f in ("table.csv", "fits.json", "tableI.csv", "tableI.md"):
            self.assertGreater(os.path.getsize(os.path.join(self.out, f)), 0, f)

    def test_table_values_round_trip(self):
        t = table.read_csv(os.path.join(self.out, "table.csv"))
        n = len(self.namesA) + len(self.namesB)
        self.assertEqual(len(t["case"]), n)
        by_case = {c: i for i, c in enumerate(t["case"])}
        for names, p, muf in ((self.namesA, self.pA, 0.15), (self.namesB, self.pB, 0.5)):
            for k, name in enumerate(names):
                i = by_case[name]
                self.assertEqual(t["mu_f"][i], muf)
                for q in ("phi", "mu", "mu_h", "mu_n", "mu_t", "J", "I", "St"):
                    self.assertEqual(t[q][i], float(p[q][k]), (name, q))
                for q in ("phi", "mu"):
                    self.assertEqual(t[q + "_stderr"][i], float(p[q + "_stderr"][k]), (name, q))
                # the synthetic chi is written as slidingFraction (the seed's bounded chi)
                self.assertEqual(t["slidingFraction"][i], float(p["chi"][k]), name)
                self.assertEqual(t["slidingFraction_stderr"][i], float(p["chi_stderr"][k]), name)
                self.assertEqual(t["eta_f"][i], float(p["eta_f"][k]))
                self.assertEqual(t["gammaDot"][i], float(p["gammaDot"][k]))
                self.assertEqual(t["strainStart"][i], 2.0)
                self.assertEqual(t["transientDetected"][i], 1.0)
        i = by_case[self.namesA[0]]
        self.assertEqual(t["myExtra"][i], 42.0)
        self.assertEqual(t["myExtra_stderr"][i], 0.5)
        self.assertEqual(t["gap"][i], 1.25e-5)
        self.assertTrue(math.isnan(t["gap_stderr"][i]))
        self.assertTrue(math.isnan(t["myExtra"][by_case[self.namesA[1]]]))
        # every contract quantity has a mean and a stderr column
        with open(os.path.join(self.out, "table.csv")) as f:
            header = next(csv.reader(f))
        for q in io.QUANTITY_KEYS:
            self.assertIn(q, header)
            self.assertIn(q + "_stderr", header)

    def test_fits_json_and_table_I(self):
        with open(os.path.join(self.out, "fits.json")) as f:
            res = json.loads(f.read(), parse_constant=lambda c: self.fail(f"non-JSON {c}"))
        self.assertEqual([g["mu_f"] for g in res["groups"]], [0.15, 0.5])
        with open(os.path.join(self.out, "tableI.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 2)
        for r, g in zip(rows, res["groups"]):
            self.assertAlmostEqual(float(r["phi_c"]), g["phi"]["phi_c"], places=12)
            self.assertAlmostEqual(float(r["alpha_mu"]), g["mu_Kmu"]["alpha_mu"], places=12)
            self.assertLess(abs(float(r["phi_c"]) - 0.60), 0.005)
            self.assertLess(abs(float(r["alpha_mu"]) / 0.029 - 1), 0.2)
        with open(os.path.join(self.out, "tableI.md"), encoding="utf-8") as f:
            md = f.read()
        self.assertIn("| μ_f | φ_c | a_φ | α_φ | μ_c | a_μ | α_μ |", md)

    def test_library_csv_round_trip(self):
        s = io.load_sweep([self.sweepB])
        path = os.path.join(self.tmp.name, "lib.csv")
        rows = table.write_csv(path, s)
        t = table.read_csv(path)
        arr = table.sweep_arrays(s)
        self.assertEqual(len(rows), len(self.namesB))
        for c, v in arr.items():
            if c in table.ID_COLUMNS:
                self.assertEqual(list(t[c]), list(v))
            else:
                np.testing.assert_array_equal(t[c], v, err_msg=c)

    def test_derived_groups_when_missing(self):
        """J, I, St, K_phi, chi are computed from the parameters when the file lacks them."""
        root = os.path.join(self.tmp.name, "derived")
        params = {"eta_f": 0.1, "rho_p": 2500.0, "d": 2e-3, "gammaDot": 5.0, "mu_f": 0.15}
        synth.write_case(root, "c", params, {"phi": (0.58, 0.001), "P": (40.0, 0.1),
                                             "mu": (0.4, 0.01), "nRolling": (80.0, 1.0),
                                             "nSliding": (20.0, 1.0)})
        s = io.read_summary(os.path.join(root, "c", io.SUMMARY_RELPATH))
        self.assertAlmostEqual(s.mean("J"), 0.1 * 5 / 40)
        self.assertAlmostEqual(s.mean("I"), 5 * 2e-3 / math.sqrt(40 / 2500))
        self.assertAlmostEqual(s.mean("St"), 2500 * 4e-6 * 5 / 0.1)
        self.assertAlmostEqual(s.mean("St"), s.mean("I") ** 2 / s.mean("J"))
        self.assertAlmostEqual(s.mean("K_phi"), s.mean("J") + 0.1 * s.mean("I") ** 2)
        self.assertAlmostEqual(s.mean("chi"), 0.25)                 # legacy: n_S/n_R
        self.assertAlmostEqual(s.mean("chiRatio"), 0.25)
        self.assertAlmostEqual(s.mean("slidingFraction"), 0.2)      # n_S/(n_S + n_R)
        self.assertEqual(s.parameters["alpha_phi"], 0.1)


class RheologyDat(unittest.TestCase):
    def test_restart_merge_unknown_column_truncated_line(self):
        with tempfile.TemporaryDirectory(prefix="postDat") as root:
            params = {"eta_f": 0.1, "rho_p": 1000.0, "d": 1e-3, "gammaDot": 2.0, "mu_f": 0.15}
            names = ["time", "strain", "phi", "P_top", "mu"]
            a = [[t, 2 * t, 0.5, 10.0, 0.3] for t in (0.0, 1.0, 2.0, 3.0)]
            b_names = names + ["newColumn"]
            b = [[t, 2 * t, 0.6, 11.0, 0.31, 7.0] for t in (2.5, 3.5)]
            synth.write_case(root, "c", params, {"phi": (0.5, 0), "P": (10, 0), "mu": (0.3, 0)},
                             dat={"0": (names, a), "2.5": (b_names, b)})
            # half-written last line in the restart file
            with open(os.path.join(root, "c", "postProcessing", "rheology", "2.5",
                                   "rheology.dat"), "a") as f:
                f.write("4.5 9.0 0.6\n")
            with warnings.catch_warnings(record=True) as w:
                warnings.simplefilter("always")
                s = io.load_rheology_dat(os.path.join(root, "c"))
            self.assertTrue(any("skipped 1 row" in str(x.message) for x in w))
            np.testing.assert_array_equal(s["time"], [0.0, 1.0, 2.0, 2.5, 3.5])
            np.testing.assert_array_equal(s["phi"], [0.5, 0.5, 0.5, 0.6, 0.6])
            np.testing.assert_array_equal(s["newColumn"][3:], [7.0, 7.0])
            self.assertTrue(np.all(np.isnan(s["newColumn"][:3])))

    def test_stale_rows_of_an_earlier_run_dropped(self):
        # issue 12: an earlier run left postProcessing/rheology/0.1/ (a restart at t = 0.1);
        # the case was re-run from 0 to 0.05 without removing postProcessing/: the 0.1 rows
        # were merged into the new run without a word
        with tempfile.TemporaryDirectory(prefix="postDat") as root:
            params = {"eta_f": 0.1, "rho_p": 1000.0, "d": 1e-3, "gammaDot": 2.0, "mu_f": 0.15}
            names = ["time", "strain", "phi"]
            old = [[t, 2 * t, 0.7] for t in (0.1, 0.125, 0.15)]
            new = [[t, 2 * t, 0.5] for t in (0.0, 0.025, 0.05)]
            synth.write_case(root, "c", params, {"phi": (0.5, 0), "P": (10, 0), "mu": (0.3, 0)},
                             dat={"0.1": (names, old), "0": (names, new)})
            with warnings.catch_warnings(record=True) as w:
                warnings.simplefilter("always")
                s = io.load_rheology_dat(os.path.join(root, "c"))
            np.testing.assert_array_equal(s["time"], [0.0, 0.025, 0.05])
            msg = [str(x.message) for x in w if "dropped" in str(x.message)]
            self.assertEqual(len(msg), 1, msg)
            self.assertIn(os.path.join("rheology", "0.1", "rheology.dat"), msg[0])
            self.assertIn("t = 0.1 .. 0.15", msg[0])

    def test_stale_restart_file_older_and_different_dropped(self):
        # an earlier run restarted at 0.1 (rows phi 0.7); the case re-run from 0 to 0.15 (rows
        # phi 0.5) overwrote 0/: the older 0.1 rows must not replace the new ones
        with tempfile.TemporaryDirectory(prefix="postDat") as root:
            params = {"eta_f": 0.1, "rho_p": 1000.0, "d": 1e-3, "gammaDot": 2.0, "mu_f": 0.15}
            names = ["time", "phi"]
            times = [0.0, 0.05, 0.1, 0.15]
            synth.write_case(root, "c", params, {"phi": (0.5, 0), "P": (10, 0), "mu": (0.3, 0)},
                             dat={"0.1": (names, [[0.1, 0.7], [0.15, 0.7]]),
                                  "0": (names, [[t, 0.5] for t in times])})
            base = os.path.join(root, "c", "postProcessing", "rheology")
            os.utime(os.path.join(base, "0.1", "rheology.dat"), (1e9, 1e9))   # older
            with warnings.catch_warnings(record=True) as w:
                warnings.simplefilter("always")
                s = io.load_rheology_dat(os.path.join(root, "c"))
            np.testing.assert_array_equal(s["time"], times)
            np.testing.assert_array_equal(s["phi"], [0.5] * 4)
            self.assertTrue(any("dropped 2 row(s)" in str(x.message) for x in w))

    def test_exact_restart_kept_without_warning(self):
        # a restart continues bit for bit: the common rows agree, whatever the file times
        with tempfile.TemporaryDirectory(prefix="postDat") as root:
            params = {"eta_f": 0.1, "rho_p": 1000.0, "d": 1e-3, "gammaDot": 2.0, "mu_f": 0.15}
            names = ["time", "phi"]
            rows = [[t, 0.5 + t] for t in (0.0, 0.05, 0.1, 0.15, 0.2)]
            synth.write_case(root, "c", params, {"phi": (0.5, 0), "P": (10, 0), "mu": (0.3, 0)},
                             dat={"0": (names, rows[:4]), "0.1": (names, rows[2:])})
            base = os.path.join(root, "c", "postProcessing", "rheology")
            os.utime(os.path.join(base, "0.1", "rheology.dat"), (1e9, 1e9))   # cp without -p
            with warnings.catch_warnings(record=True) as w:
                warnings.simplefilter("always")
                s = io.load_rheology_dat(os.path.join(root, "c"))
            np.testing.assert_array_equal(s["time"], [r[0] for r in rows])
            self.assertFalse([str(x.message) for x in w])

    def test_no_strain_column_uses_gammaDot(self):
        with tempfile.TemporaryDirectory(prefix="postDat") as root:
            synth.write_case(root, "c", {"eta_f": 1, "rho_p": 1, "d": 1, "gammaDot": 3,
                                         "mu_f": 0.1},
                             {"phi": (0.5, 0), "P": (10, 0), "mu": (0.3, 0)},
                             dat={"0": (["time", "phi"], [[0, 0.5], [1, 0.55]])})
            s = io.load_rheology_dat(os.path.join(root, "c"), gammaDot=3.0)
            np.testing.assert_array_equal(s["strain"], [0.0, 3.0])


if __name__ == "__main__":
    unittest.main()
