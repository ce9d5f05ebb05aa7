"""post.errors: malformed input gives a clear error naming the file and the key, and the CLI
exits non-zero; an empty sweep says so."""
import json
import os
import tempfile
import unittest

import postutil
import synth
from rheology import io

GOOD_PARAMS = {"eta_f": 0.1, "rho_f": 1000.0, "rho_p": 1000.0, "d": 1e-3, "gammaDot": 10.0,
               "P_imposed": 50.0, "mu_f": 0.15, "e_dry": 0.97, "alpha_phi": 0.1,
               "Lx": 0.01, "Lz": 0.01}
GOOD_Q = {"phi": {"mean": 0.58, "stderr": 0.001}, "P": {"mean": 50.0, "stderr": 0.5},
          "mu": {"mean": 0.4, "stderr": 0.01}}


def good():
    return {"case": "c", "parameters": dict(GOOD_PARAMS),
            "window": {"strainStart": 1, "strainEnd": 5, "samples": 10,
                       "transientDetected": True},
            "quantities": json.loads(json.dumps(GOOD_Q))}


class Malformed(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="postErr")
        self.root = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def _write(self, obj=None, text=None, name="bad"):
        path = synth.write_case(self.root, name, None, None, raw=obj if obj is not None else {})
        if text is not None:
            with open(path, "w") as f:
                f.write(text)
        return path

    def _expect(self, path, *fragments, cli=True):
        with self.assertRaises(io.RheologyInputError) as cm:
            io.read_summary(path)
        msg = str(cm.exception)
        self.assertIn(path, msg)
        for frag in fragments:
            self.assertIn(frag, msg)
        if not cli:           # (each CLI run costs ~1 s of interpreter start-up)
            return
        # the CLI: non-zero exit, the same message on stderr, no traceback, no output files
        proc = postutil.run_cli("collect", self.root, "-o", os.path.join(self.root, "out"))
        self.assertEqual(proc.returncode, 1, proc.stderr)
        self.assertIn("suspensionPost: error:", proc.stderr)
        self.assertIn(path, proc.stderr)
        for frag in fragments:
            self.assertIn(frag, proc.stderr)
        self.assertNotIn("Traceback", proc.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.root, "out", "table.csv")))

    def test_good_file_is_accepted(self):          # the control for the cases below
        path = self._write(good())
        s = io.read_summary(path)
        self.assertEqual(s.case, "c")
        proc = postutil.run_cli("collect", self.root, "-o", os.path.join(self.root, "out"),
                                "--no-plots")
        self.assertEqual(proc.returncode, 0, proc.stderr)

    def test_missing_quantities(self):
        obj = good()
        del obj["quantities"]
        self._expect(self._write(obj), "missing key 'quantities'")

    def test_missing_quantity_phi(self):
        obj = good()
        del obj["quantities"]["phi"]
        self._expect(self._write(obj), "missing key 'quantities.phi'", cli=False)

    def test_missing_mean(self):
        obj = good()
        obj["quantities"]["mu"] = {"stderr": 0.1}
        self._expect(self._write(obj), "missing key 'quantities.mu.mean'", cli=False)

    def test_missing_parameter(self):
        obj = good()
        del obj["parameters"]["eta_f"]
        self._expect(self._write(obj), "missing key 'parameters.eta_f'")

    def test_not_a_number(self):
        obj = good()
        obj["quantities"]["phi"]["mean"] = "0.58x"
        self._expect(self._write(obj), "quantities.phi.mean", "expected a number", cli=False)

    def test_invalid_json(self):
        self._expect(self._write(text='{"case": "c", "parameters": {'), "not valid JSON")

    def test_one_bad_file_among_good_ones(self):
        synth.write_case(self.root, "ok1", None, None, raw=good())
        obj = good()
        del obj["parameters"]["gammaDot"]
        self._expect(self._write(obj, name="zz_bad"), "parameters.gammaDot")


class EmptyOrMissing(unittest.TestCase):
    def test_empty_sweep(self):
        with tempfile.TemporaryDirectory(prefix="postEmpty") as root:
            os.makedirs(os.path.join(root, "case", "postProcessing", "rheology"))
            with self.assertRaises(io.RheologyInputError) as cm:
                io.load_sweep([root])
            self.assertIn("no postProcessing/rheology/summary.json found below", str(cm.exception))
            proc = postutil.run_cli("collect", root, "-o", os.path.join(root, "out"))
            self.assertEqual(proc.returncode, 1)
            self.assertIn("no postProcessing/rheology/summary.json found below", proc.stderr)
            self.assertIn(root, proc.stderr)

    def test_missing_directory(self):
        proc = postutil.run_cli("collect", "/nonexistent/sweep", "-o", "/tmp/unused_out")
        self.assertEqual(proc.returncode, 1)
        self.assertIn("/nonexistent/sweep: not a directory", proc.stderr)

    def test_case_without_time_series(self):
        with tempfile.TemporaryDirectory(prefix="postCase") as root:
            synth.write_case(root, "c", None, None, raw=good())
            proc = postutil.run_cli("case", os.path.join(root, "c"))
            self.assertEqual(proc.returncode, 1)
            self.assertIn("rheology.dat", proc.stderr)

    def test_bad_dat_header(self):
        with tempfile.TemporaryDirectory(prefix="postDat") as root:
            d = os.path.join(root, "c", "postProcessing", "rheology", "0")
            os.makedirs(d)
            with open(os.path.join(d, "rheology.dat"), "w") as f:
                f.write("0 1 2\n")
            with self.assertRaises(io.RheologyInputError) as cm:
                io.load_rheology_dat(os.path.join(root, "c"))
            self.assertIn(os.path.join(d, "rheology.dat"), str(cm.exception))

    def test_usage_error(self):
        proc = postutil.run_cli("collect")
        self.assertEqual(proc.returncode, 2)

    def test_negative_alpha_phi(self):
        # alpha_phi = 1/St_{v->i}: a negative (or nan) value is refused before
        # anything is read or written
        for value in ("-0.1", "nan"):
            with tempfile.TemporaryDirectory(prefix="postAlpha") as root:
                out = os.path.join(root, "out")
                proc = postutil.run_cli("collect", root, "-o", out, "--alpha-phi", value)
                self.assertEqual(proc.returncode, 2, proc.stderr)
                self.assertIn(f"--alpha-phi {value} must be >= 0", proc.stderr)
                self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()
