"""post.network: Fig. 3 force-network snapshots (bin/rheology/network.py, forceNetwork_pvbatch.py).

A tiny synthetic contacts.h5 + contacts.xdmf in the layout of ContactNetworkWriter (two steps;
the last has 8 contacts with known forces and states and one lubrication-only pair) is rendered
with pvbatch; the three PNGs must be real images (rolling coloured and different from sliding)
and the json numbers must equal the synthetic ones. Skipped when pvbatch or xvfb-run is missing.
"""
import json
import os
import shutil
import tempfile
import unittest

import numpy as np

from rheology import network

HAVE_PV = shutil.which("pvbatch") is not None and (
    shutil.which("xvfb-run") is not None or bool(os.environ.get("DISPLAY")))

ATTRIBUTE_XML = """        <Attribute Name="{attr}" AttributeType="Scalar" Center="Cell">
          <DataItem Dimensions="{{m}}" NumberType="{kind}" Precision="{prec}" Format="HDF">contacts.h5:/{{name}}/{attr}</DataItem>
        </Attribute>
"""
# the layout ContactNetworkWriter writes (src/particleIO), attributes in its order
STEP_XML = ("""      <Grid Name="{name}" GridType="Uniform">
        <Time Value="{time!r}"/>
        <Topology TopologyType="Polyline" NumberOfElements="{m}" NodesPerElement="2">
          <DataItem Dimensions="{m} 2" NumberType="Int" Precision="8" Format="HDF">contacts.h5:/{name}/connectivity</DataItem>
        </Topology>
        <Geometry GeometryType="XYZ">
          <DataItem Dimensions="{n} 3" NumberType="Float" Precision="8" Format="HDF">contacts.h5:/{name}/points</DataItem>
        </Geometry>
""" + "".join(ATTRIBUTE_XML.format(attr=a, kind=k, prec=p) for a, k, p in (
    ("idA", "Int", 8), ("idB", "Int", 8), ("lubricationForce", "Float", 8),
    ("normalForce", "Float", 8), ("state", "Int", 4), ("tangentialForce", "Float", 8)))
    + """      </Grid>
""")
HEAD = """<?xml version="1.0" ?>
<!DOCTYPE Xdmf SYSTEM "Xdmf.dtd" []>
<Xdmf Version="2.0" xmlns:xi="http://www.w3.org/2001/XInclude">
  <Domain>
    <Grid Name="contacts" GridType="Collection" CollectionType="Temporal">
"""
TAIL = """    </Grid>
  </Domain>
</Xdmf>
"""

D = 1.0e-3   # particle diameter, m
# last step: 8 contacts + one lubrication-only pair (F_n = F_t = 0, state 0)
FN = 1e-3 * np.array([1.0, 2.0, 1.5, 0.5, 3.0, 1.0, 2.5, 0.8, 0.0])
FT = 1e-3 * np.array([0.3, 0.1, 0.6, 0.2, 0.9, 0.05, 0.4, 0.24, 0.0])
STATE = np.array([0, 0, 1, 0, 1, 0, 1, 1, 0], dtype=np.int32)
TIMES = [0.05, 0.1]


def write_case(directory):
    import h5py
    os.makedirs(directory, exist_ok=True)
    h5 = os.path.join(directory, "contacts.h5")
    xml = [HEAD]
    with h5py.File(h5, "w") as f:
        f.attrs["particleIO_format"] = np.bytes_("particleIO.ContactNetwork")
        f.attrs["particleIO_version"] = 1
        for k, t in enumerate(TIMES):
            name = "step_%06d" % k
            if k == len(TIMES) - 1:
                fn, ft, st = FN, FT, STATE
            else:   # an earlier step with other numbers: must not be used
                fn, ft, st = 10 * FN[:3], 10 * FT[:3], np.ones(3, dtype=np.int32)
            m = len(fn)
            rng = np.random.default_rng(k)
            a = np.column_stack([rng.uniform(0, 5 * D, m), rng.uniform(0, 5 * D, m),
                                 rng.uniform(0, 5 * D, m)])
            ang = rng.uniform(0, 2 * np.pi, m)
            b = a + D * np.column_stack([np.cos(ang), np.sin(ang), np.zeros(m)])
            pts = np.empty((2 * m, 3))
            pts[0::2], pts[1::2] = a, b
            g = f.create_group(name)
            g.attrs["time"] = t
            g["connectivity"] = np.arange(2 * m, dtype=np.int64).reshape(m, 2)
            g["points"] = pts
            g["idA"] = np.arange(m, dtype=np.int64)
            g["idB"] = np.arange(m, dtype=np.int64) + 100
            g["lubricationForce"] = np.full(m, 1e-5)
            g["normalForce"] = fn
            g["state"] = st.astype(np.int32)
            g["tangentialForce"] = ft
            xml.append(STEP_XML.format(name=name, time=t, m=m, n=2 * m))
    xml.append(TAIL)
    path = os.path.join(directory, "contacts.xdmf")
    with open(path, "w") as f:
        f.write("".join(xml))
    return path


def expected():
    c = FN > 0
    mean_f = float(np.mean(np.sqrt(FN[c] ** 2 + FT[c] ** 2)))
    roll = (FT > 0) & (STATE == 0)
    slide = (FT > 0) & (STATE == 1)
    return mean_f, roll, slide


@unittest.skipUnless(HAVE_PV, "pvbatch or xvfb-run not installed (etc/installDependencies)")
class ForceNetwork(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="postNetwork")
        cls.xdmf = write_case(os.path.join(cls.tmp.name, "postProcessing"))
        cls.prefix = os.path.join(cls.tmp.name, "fig3", "synthetic")
        cls.result = network.render_force_network(cls.xdmf, cls.prefix, title="synthetic")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def read(self, name):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.image as mpimg
        path = "%s_%s.png" % (self.prefix, name)
        self.assertTrue(os.path.isfile(path), path)
        self.assertGreater(os.path.getsize(path), 5_000, path)
        img = mpimg.imread(path)[..., :3]
        self.assertGreaterEqual(min(img.shape[:2]), 800, path)
        return img

    def test_images(self):
        imgs = {n: self.read(n) for n in ("tangential", "rolling", "sliding")}
        for name, img in imgs.items():
            # coloured pixels (the tubes), not just black text on white
            sat = img.max(axis=-1) - img.min(axis=-1)
            self.assertGreater(np.count_nonzero(sat > 0.25), 200, name)
        diff = np.abs(imgs["rolling"] - imgs["sliding"]).max(axis=-1)
        self.assertGreater(np.count_nonzero(diff > 0.1), 200, "rolling and sliding images equal")

    def test_numbers(self):
        r = self.result
        mean_f, roll, slide = expected()
        self.assertAlmostEqual(r["time"], TIMES[-1], places=12)
        self.assertEqual(r["n_lines"], len(FN))
        self.assertEqual(r["n_contacts"], int(np.count_nonzero(FN > 0)))
        self.assertEqual(r["n_rolling"], int(roll.sum()))
        self.assertEqual(r["n_sliding"], int(slide.sum()))
        self.assertEqual(r["n_rolling"], 4)
        self.assertEqual(r["n_sliding"], 4)
        self.assertLessEqual(abs(r["mean_total_force"] - mean_f), 1e-12 * mean_f)
        x = FT / mean_f
        for key, sel in (("rolling", roll), ("sliding", slide), ("tangential", FT > 0)):
            self.assertEqual(r[key]["count"], int(sel.sum()), key)
            self.assertLessEqual(abs(r[key]["max"] - x[sel].max()), 1e-12 * x[sel].max(), key)
            self.assertLessEqual(abs(r[key]["mean"] - x[sel].mean()), 1e-12 * x[sel].mean(), key)
        self.assertEqual(r["color_range"][0], 0.0)
        self.assertAlmostEqual(r["color_range"][1] / x.max(), 1.0, places=12)
        with open(self.prefix + "_network.json") as f:
            self.assertEqual(json.load(f), r)

    def test_missing_file(self):
        missing = os.path.join(self.tmp.name, "nowhere", "contacts.xdmf")
        with self.assertRaises(RuntimeError) as cm:
            network.render_force_network(missing, os.path.join(self.tmp.name, "x"))
        self.assertIn(missing, str(cm.exception))

    def test_empty_file(self):
        empty = os.path.join(self.tmp.name, "empty.xdmf")
        open(empty, "w").close()
        with self.assertRaises(RuntimeError) as cm:
            network.render_force_network(empty, os.path.join(self.tmp.name, "y"))
        self.assertIn(empty, str(cm.exception))
        self.assertIn("empty", str(cm.exception))


if __name__ == "__main__":
    unittest.main()
