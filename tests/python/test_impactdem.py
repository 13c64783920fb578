"""The Python package (python/impactdem, docs/python.md) against real runs of
the built executable: run() with overrides, read_run of an explicit and an
impact run, read_sweep of a small sweep (its rows against the runs'
summaries), read_fits, read_integrators, and the worked example.

usage: python3 tests/python/test_impactdem.py IMPACTDEM_EXE SOURCE_DIR WORK_DIR
(CTest `python_package`, PYTHONPATH = SOURCE_DIR/python)."""
import json
import os
import shutil
import subprocess
import sys
import unittest

import impactdem

EXE, SRC, WORK = sys.argv[1:4]

with open(os.path.join(SRC, "tests", "data", "tiny-impact.toml")) as _f:
    TINY_IMPACT = _f.read()
SWEEP = """[sweep]
scene = "bed.toml"
[[grid]]
projectile_density = [3000.0, 6394.0]
speed = [0.5]
grain_density = [200.0]
tangential_update = ["half_step", "synchronized"]
"""


def sh(*cmd):
    return subprocess.run(list(cmd), check=True, capture_output=True, text=True,
                          env=dict(os.environ, OMP_WAIT_POLICY="passive"))


class Package(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(WORK, ignore_errors=True)
        os.makedirs(WORK)
        with open(os.path.join(WORK, "bed.toml"), "w") as f:
            f.write(TINY_IMPACT)
        with open(os.path.join(WORK, "sweep.toml"), "w") as f:
            f.write(SWEEP)
        cls.sweep_dir = os.path.join(WORK, "sweep")
        sh(EXE, "sweep", os.path.join(WORK, "sweep.toml"), "-o", cls.sweep_dir, "--jobs", "2", "--threads", "1",
           "--quiet")
        cls.fit_dir = os.path.join(WORK, "fit")
        sh(EXE, "fit", cls.sweep_dir, "-o", cls.fit_dir)
        cls.integrators_dir = os.path.join(WORK, "integrators")
        sh(EXE, "integrators", "-o", cls.integrators_dir, "--fast", "--schemes", "verlet,arkode", "--cases", "binary")

    def test_run_with_overrides_reads_the_explicit_run(self):
        scene = os.path.join(SRC, "validation", "wall_impact", "scene.toml")
        r = impactdem.run(scene, os.path.join(WORK, "wall"), executable=EXE, integrator__dt=2.5e-6,
                          output__interval=2e-5)
        self.assertEqual(r.kind, "explicit")
        self.assertEqual(r.scene["integrator"]["dt"], 2.5e-6)  # the override reached the run
        self.assertEqual(list(r.series.columns), ["t", "id", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz"])
        self.assertEqual(r.series.attrs["units"]["wz"], "1/s")
        self.assertAlmostEqual(r.series.t.diff().iloc[1], 2e-5, places=12)
        e = r.summary["contacts"][0]["restitution"]
        self.assertTrue(0.49 < e < 0.56, e)
        self.assertIn("dependencies", r.provenance)
        with self.assertRaises(subprocess.CalledProcessError):  # a bad override fails with the CLI's message
            impactdem.run(scene, os.path.join(WORK, "bad"), executable=EXE, integrator__dt=-1.0)
        with self.assertRaises(ValueError):
            impactdem.run(scene, os.path.join(WORK, "bad"), executable=EXE, dt=1.0)

    def test_read_sweep_has_one_row_per_case_with_its_parameters_and_results(self):
        s = impactdem.read_sweep(self.sweep_dir)
        self.assertEqual(len(s), 4)
        self.assertEqual(sorted(s.tangential_update.unique()), ["half_step", "synchronized"])
        self.assertEqual(s.attrs["units"]["final_depth"], "m")
        for _, row in s.iterrows():
            with open(os.path.join(self.sweep_dir, "runs", row.id, "summary.json")) as f:
                summary = json.load(f)
            self.assertEqual(row.final_depth, summary["final_depth"])
            self.assertEqual(row.projectile_mass, summary["projectile"]["mass"])
            self.assertEqual(row.bed_id, "rho0200")
            self.assertEqual(row.tangential_update == "synchronized", row.id.endswith("-sync"))
        run = impactdem.read_run(os.path.join(self.sweep_dir, "runs", s.id.iloc[0]))
        self.assertEqual(run.kind, "impact")
        self.assertEqual(run.series.attrs["units"]["depth"], "m")
        # sampled every 1e-4 s: never past the every-step maximum of the summary
        self.assertLessEqual(run.series.depth.max(), run.summary["max_depth"] + 1e-10)  # (10 digits in the CSV)
        self.assertEqual(len(run.series), 1 + round(run.series.t.iloc[-1] / 1e-4))

    def test_read_fits_and_the_worked_example(self):
        fits = impactdem.read_fits(self.fit_dir)
        self.assertEqual(len(fits["update_study"]["pairs"]), 1)
        self.assertEqual(fits["ensembles"][0]["final_depth"]["n"], 1)
        out = subprocess.run([sys.executable, os.path.join(SRC, "python", "examples", "depth_vs_mass.py"),
                              self.sweep_dir, os.path.join(WORK, "d_m.png")], check=True, capture_output=True,
                             text=True, env=dict(os.environ))
        self.assertIn("projectile_mass", out.stdout)
        rows = [line.split() for line in out.stdout.splitlines()[1:] if line.split()[:1] == ["0.5"]]
        self.assertEqual(len(rows), 2, out.stdout)  # two masses at 0.5 m/s, one seed each

    def test_read_integrators_has_a_row_per_run_and_an_error_column_per_observable(self):
        i = impactdem.read_integrators(self.integrators_dir)
        self.assertEqual(len(i[i.scheme == "verlet"]), 5)   # the --fast Δt ladder
        self.assertEqual(len(i[i.scheme == "arkode"]), 3)   # the --fast tolerances
        self.assertIn("error_restitution", i.columns)
        self.assertTrue((i[i.scheme == "verlet"].error_restitution > 0).all())

    def test_every_json_output_names_its_schema_and_the_unit_of_every_number(self):
        d = os.path.join(WORK, "contact")
        sh(EXE, "contact", "-o", d, "--fast", "--laws", "paper")
        sh(EXE, "run", os.path.join(SRC, "validation", "wall_impact", "scene.toml"), "-o", os.path.join(WORK, "w2"))
        files = []
        for root, _, names in os.walk(WORK):
            files += [os.path.join(root, n) for n in names if n.endswith(".json") and "cluster" not in root]
        kinds = {os.path.basename(f) for f in files}
        for want in ("summary.json", "provenance.json", "run.json", "fits.json", "integrators.json",
                     "contact_suite.json", "sweep-sweep.json"):
            self.assertIn(want, kinds)
        for f in files:
            with open(f) as fh:
                j = json.load(fh)
            self.assertEqual(j.get("schema_version"), 1, f)
            numeric = set()

            def walk(v, path):
                if isinstance(v, bool) or v is None:
                    return
                if isinstance(v, (int, float)):
                    numeric.add(path)
                elif isinstance(v, dict):
                    for k, x in v.items():
                        if not (path == "" and k in ("units", "schema_version")):
                            walk(x, f"{path}.{k}" if path else k)
                elif isinstance(v, list):
                    for x in v:
                        walk(x, path if isinstance(x, (int, float)) and not isinstance(x, bool) else path + "[]")
            walk(j, "")
            self.assertEqual(set(j["units"]), numeric, f)
            unknown = sorted(k for k, u in j["units"].items() if u == "?")
            self.assertEqual(unknown, [], f)
        with open(os.path.join(self.sweep_dir, "runs", "rho0200-m0.20g-u0.50", "summary.json")) as fh:
            units = json.load(fh)["units"]
        self.assertEqual((units["final_depth"], units["dt"], units["projectile.mass"]), ("m", "s", "kg"))
        with open(os.path.join(self.sweep_dir, "beds", "rho0200", "summary.json")) as fh:
            bed = json.load(fh)
        self.assertIn("dt", bed)          # one name per quantity: the bed's Δt is "dt" as the impact's
        self.assertIsNone(bed["error"])   # and its failure "error"

    def test_every_csv_output_names_the_unit_of_every_column_in_its_csvw_metadata(self):
        sh(EXE, "run", os.path.join(SRC, "validation", "wall_impact", "scene.toml"), "-o", os.path.join(WORK, "w3"))
        seen = {}
        for root, _, names in os.walk(WORK):
            for n in names:
                if not n.endswith(".csv") or "cluster" in root:
                    continue
                path = os.path.join(root, n)
                with open(path) as fh:
                    header = fh.readline().rstrip("\n").split(",")
                with open(path + "-metadata.json") as fh:
                    meta = json.load(fh)
                self.assertEqual(meta["@context"], "http://www.w3.org/ns/csvw", path)
                self.assertEqual(meta["url"], n, path)
                columns = meta["tableSchema"]["columns"]
                self.assertEqual([c["name"] for c in columns], header, path)
                for c in columns:
                    self.assertIn(c["datatype"], ("double", "integer", "string"), path)
                    seen[(n, c["name"])] = c["schema:unitText"]
        expected = {("trajectory.csv", "t"): "s", ("trajectory.csv", "wz"): "1/s", ("trajectory.csv", "id"): "",
                    ("series.csv", "depth"): "m", ("series.csv", "projectile_ke"): "J",
                    ("series.csv", "time"): "s", ("series.csv", "max_speed"): "m/s",
                    ("splash.csv", "speed"): "m/s", ("splash.csv", "kind"): "",
                    ("profile.csv", "z"): "m", ("profile.csv", "packing_fraction"): ""}
        for key, unit in expected.items():
            self.assertEqual(seen.get(key), unit, key)
        self.assertEqual(impactdem.read_run(os.path.join(WORK, "w3")).series.attrs["units"]["vz"], "m/s")

    def test_a_directory_without_a_run_is_refused(self):
        with self.assertRaises(FileNotFoundError):
            impactdem.read_run(WORK)
        with self.assertRaises(FileNotFoundError):
            impactdem.read_sweep(os.path.join(WORK, "nowhere"))


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
