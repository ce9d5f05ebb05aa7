"""post.collapse: the collapse quantified (issue 10) on synthetic sweeps with a known truth.

Synthetic data as in post.fits (synth.make_points: 3 viscosities x 10 cases, 1 % noise, truth
alpha_phi = 0.1, alpha_mu = 0.029). Checked:
* collapse_scatter: at the true alpha the scatter of 1 - phi/phi_c about a_phi K^(1/2) is the
  noise (chi2_red 0.3-2 with the quoted 1 % errors), at alpha 0.01 and 1 its rms is at least
  twice that at the true alpha, and the residual relative to the law is the 1 % noise (< 1.5 %)
  at the true alpha and twice that off it; the same for mu/mu_c - 1 with alpha_mu;
* fit_phi_collapse: alpha_phi, phi_c and a_phi within 4 of their (small) standard errors;
* alpha_order: with the seed's alphas (ratio 0.29) at least 95 % of the resamples have
  alpha_mu < alpha_phi; with alpha_mu = alpha_phi the fraction lies between 10 % and 90 %;
* trend_in_log: chi = c St/(1 + c St) rises at every step with a slope > 3 standard errors
  (the straight line in log St misfits the sigmoid, which the reduced chi^2 puts in the error);
  chi constant + noise has a slope within 4 standard errors of 0.
"""
import unittest

import numpy as np

import postutil  # noqa: F401  (sys.path)
import synth
from rheology import fits


class CollapseScatter(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.p = synth.make_points(seed=1)

    def _check(self, law, y, se, true_alpha):
        p = self.p
        rows = fits.collapse_scatter(p["J"], p["I"], y, se, law, alphas=(0.01, true_alpha, 1.0))
        rms = {r["alpha"]: r["rms"] for r in rows}
        chi2 = {r["alpha"]: r["chi2_red"] for r in rows}
        self.assertTrue(0.3 < chi2[true_alpha] < 2.0, rows)
        self.assertGreater(rms[0.01], 2 * rms[true_alpha], rows)
        self.assertGreater(rms[1.0], 2 * rms[true_alpha], rows)
        rel = {r["alpha"]: r["rel_rms"] for r in rows}     # the 1 % noise, relative
        self.assertLess(rel[true_alpha], 0.015, rows)
        self.assertGreater(min(rel[0.01], rel[1.0]), 2 * rel[true_alpha], rows)

    def test_phi(self):
        self._check("phi", self.p["phi"], self.p["phi_stderr"], synth.TRUE["alpha_phi"])

    def test_mu(self):
        self._check("mu", self.p["mu"], self.p["mu_stderr"], synth.TRUE["alpha_mu"])

    def test_fitted_row_is_no_worse_than_fixed(self):
        p = self.p
        a = fits.collapse_alpha(p["J"], p["I"], p["phi"], p["phi_stderr"])["alpha"]
        rows = fits.collapse_scatter(p["J"], p["I"], p["phi"], p["phi_stderr"], "phi", fitted=a)
        fitted = [r for r in rows if r["label"] == "fitted"]
        self.assertEqual(len(fitted), 1)
        for r in rows:
            self.assertGreaterEqual(r["chi2_red"], fitted[0]["chi2_red"] * (1 - 1e-6), rows)


class PhiCollapseFit(unittest.TestCase):
    def test_recovers_alpha_phi_phi_c_a_phi(self):
        p = synth.make_points(seed=1)
        r = fits.fit_phi_collapse(p["J"], p["I"], p["phi"], p["phi_stderr"])
        T = synth.TRUE
        for key, rel in (("phi_c", 0.005), ("a_phi", 0.03), ("alpha_phi", 0.3)):
            self.assertLessEqual(abs(r[key] - T[key]), 4 * r[key + "_se"], (key, r))
            self.assertLess(r[key + "_se"], rel * T[key], (key, r))
        self.assertFalse(r["at_bound"])


class AlphaOrder(unittest.TestCase):
    def test_seed_alphas_are_ordered(self):
        p = synth.make_points(seed=2, n_per_eta=6)
        r = fits.alpha_order(p["J"], p["I"], p["phi"], p["phi_stderr"], p["mu"], p["mu_stderr"],
                             n_boot=200)
        self.assertGreater(r["n_boot"], 150)
        self.assertLess(r["ratio"], 1.0, r)
        self.assertGreaterEqual(r["fraction_mu_below_phi"], 0.95, r)
        self.assertLess(r["log10_ratio_95"][1], 0.0, r)

    def test_equal_alphas_are_not_ordered(self):
        true = dict(synth.TRUE, alpha_mu=synth.TRUE["alpha_phi"])
        p = synth.make_points(true=true, seed=3, n_per_eta=6)
        r = fits.alpha_order(p["J"], p["I"], p["phi"], p["phi_stderr"], p["mu"], p["mu_stderr"],
                             n_boot=200)
        self.assertTrue(0.1 < r["fraction_mu_below_phi"] < 0.9, r)
        lo, hi = r["log10_ratio_95"]
        self.assertTrue(lo < 0.0 < hi, r)

    def test_too_few_points(self):
        r = fits.alpha_order([0.1, 0.2, 0.3], [0.1, 0.2, 0.3], [0.5] * 3, None, [0.4] * 3, None)
        self.assertEqual(r["n_boot"], 0)
        self.assertIn("note", r)


class ChiTrend(unittest.TestCase):
    def test_rising(self):
        St = np.array([0.01, 0.05, 0.2, 0.65])
        chi = fits.chi_St_model(St, 3.0)
        r = fits.trend_in_log(St, chi * (1 + 0.01 * np.array([1, -1, 1, -1])), 0.01 * chi)
        self.assertTrue(r["rises_at_every_step"])
        self.assertGreater(r["slope"], 3 * r["slope_se"], r)

    def test_flat(self):
        St = np.geomspace(0.01, 300, 8)
        chi = 0.5 + 0.005 * np.random.default_rng(4).standard_normal(8)
        r = fits.trend_in_log(St, chi, np.full(8, 0.005))
        self.assertLess(abs(r["slope"]), 4 * r["slope_se"], r)
        self.assertFalse(r["rises_at_every_step"])


if __name__ == "__main__":
    unittest.main()
