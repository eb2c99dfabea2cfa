"""Unit tests of tools/jsbsim_corpus.py's comparison, on CSV files written here (no JSBSim needed)."""
import math
import os
import shutil
import sys
import tempfile
import unittest

sys.dont_write_bytecode = True  # (no __pycache__ in the source tree)

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import jsbsim_corpus as jc  # noqa: E402

HEADER = "Time,/fdm/jsbsim/position/h-sl-ft,/fdm/jsbsim/velocities/vc-kts,/fdm/jsbsim/attitude/phi-deg," \
         "/fdm/jsbsim/attitude/theta-deg,/fdm/jsbsim/attitude/psi-deg\n"


class CompareTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="avsim_corpus_test_")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def write(self, name, rows):
        path = os.path.join(self.dir, name)
        with open(path, "w") as f:
            f.write(HEADER)
            for r in rows:
                f.write(",".join(repr(float(v)) for v in r) + "\n")
        return path

    def reference(self):
        # 10 Hz for 10 s: climbing at 10 ft/s, 100 kt, level, heading through north (358 -> 2 deg)
        return [(0.1 * k, 1000 + k, 100.0, 0.0, 2.0, (358.0 + 0.4 * k) % 360.0) for k in range(101)]

    def test_equal_runs_agree_and_report_zero_differences(self):
        ref = self.write("j.csv", self.reference())
        maxima = {}
        self.assertIsNone(jc.compare(ref, ref, 10.0, maxima))
        self.assertEqual(set(maxima), {"altitude", "CAS", "roll", "pitch", "heading"})
        self.assertTrue(all(v == 0.0 for v in maxima.values()))

    def test_heading_wraps_and_rows_are_interpolated(self):
        ref = self.write("j.csv", self.reference())
        # ours at other times (every 0.05 s, offset 0.025 s) and with heading written as -2..+2 deg
        ours = [(0.025 + 0.05 * k, 1000 + 10 * (0.025 + 0.05 * k), 100.0, 0.0, 2.0,
                 -2.0 + 4.0 * (0.025 + 0.05 * k)) for k in range(202)]
        ours.insert(0, (0.0, 1000, 100.0, 0.0, 2.0, -2.0))
        maxima = {}
        self.assertIsNone(jc.compare(ref, self.write("o.csv", ours), 10.0, maxima))
        self.assertLess(maxima["heading"], 1e-9)
        self.assertLess(maxima["altitude"], 1e-9)

    def test_the_first_quantity_past_its_tolerance_is_named_with_time_and_size(self):
        ref_rows = self.reference()
        ours = [list(r) for r in ref_rows]
        for r in ours:
            if r[0] >= 4.0 - 1e-9:
                r[4] += 3.5          # pitch 3.5 deg off from 4 s
            if r[0] >= 6.0 - 1e-9:
                r[1] += 60.0         # altitude 60 ft off from 6 s
        diff = jc.compare(self.write("j.csv", ref_rows), self.write("o.csv", ours), 10.0)
        self.assertEqual(diff[0], "pitch")
        self.assertAlmostEqual(diff[1], 4.0, places=6)
        self.assertAlmostEqual(diff[2], 3.5, places=6)
        # past the span nothing counts
        self.assertIsNone(jc.compare(self.write("j2.csv", ref_rows), self.write("o2.csv", ours), 3.9))

    def test_a_run_that_stops_early_or_goes_non_finite_diverges(self):
        ref = self.write("j.csv", self.reference())
        short = self.write("o.csv", self.reference()[:50])  # ours ends at 4.9 s
        diff = jc.compare(ref, short, 10.0)
        self.assertIsNotNone(diff)
        self.assertTrue(math.isinf(diff[2]))
        self.assertIn("stopped at 4.90 s", diff[3])
        rows = [list(r) for r in self.reference()]
        rows[30][2] = float("nan")  # CAS NaN at 3 s
        diff = jc.compare(ref, self.write("n.csv", rows), 10.0)
        self.assertEqual(diff[0], "CAS")
        self.assertAlmostEqual(diff[1], 3.0, places=6)

    def test_script_facts(self):
        path = os.path.join(self.dir, "s.xml")
        with open(path, "w") as f:
            f.write('<?xml version="1.0"?>\n<?xml-stylesheet type="text/xsl" href="x.xsl"?>\n'
                    '<runscript name="t"><use aircraft="c172x" initialize="reset00"/>'
                    '<run start="0" end="250" dt="0.01"/></runscript>\n')
        self.assertEqual(jc.script_facts(path), ("c172x", "reset00", 250.0))
        with open(path, "w") as f:
            f.write('<?xml version="1.0"?>\n<output name="x.csv" type="CSV"/>\n')
        self.assertIsNone(jc.script_facts(path))


if __name__ == "__main__":
    unittest.main()
