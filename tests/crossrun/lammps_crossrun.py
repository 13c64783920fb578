#!/usr/bin/env python3
"""The bed-scale cross-run against LAMMPS (docs/validation.md, "Same law, two
engines"): a law's quick bed of the study across laws (sweeps/quick-laws.toml)
and the quick reference projectile, started in both engines from one LAMMPS
data file and run 4000 steps (20 ms).
Checks: after 200 steps the largest grain position difference is below
1e-9 m; up to 20 ms the projectile's depth agrees within 1 % (wherever the
depth is at least 1 mm). Prints how the difference grows.
With REST_STEPS > 0 both engines then go on from the same start for that
many steps (impactdem stops at rest, docs/impact.md), and their depths at
impactdem's time to rest (its D) must agree within the seed spread of D at
this scale. The engines' runs are
two realisations of the impact after ≈ 1000 steps (their difference grows
from round-off to the grains' scale by then), so D_LAMMPS − D_impactdem has
the sd √2 σ, σ = 0.107 cm the sd of D over 8 bed seeds of the paper law's
quick reference impact (docs/validation.md, "Static friction at the
projectile's size ratio"); the bound is 3 √2 σ = 0.45 cm.
usage: lammps_crossrun.py IMPACTDEM LMP SOURCE_DIR WORK_DIR [LAW [RANKS [REST_STEPS]]]
  LAW: spring_dashpot (LAMMPS's own pair granular; the default) or paper
       (the project's styles, lammps/src: an LMP built by
       scripts/lammps/build-lammps.sh); RANKS > 1 runs LMP under mpirun."""
import csv, importlib.util, json, os, shutil, statistics, subprocess, sys

LAWS = {  # law: (its --set, its bed in sweeps/quick-laws.toml)
    "spring_dashpot": (['--set', 'contact={model="spring_dashpot", kn=745.73, kt=1000.0, restitution=0.5, mu=0.1}'],
                       "spring_dashpot-rho0200-s2013"),
    "paper": ([], "rho0200-s2013"),
}
STEPS, DUMP_EVERY, DT = 4000, 200, 5e-6
SEED_SD = 0.107e-2  # m: sd of D over 8 quick bed seeds, paper law (docs/validation.md)
DEPTH_BOUND = 3.0 * 2.0 ** 0.5 * SEED_SD  # m: 3 sd of the difference of two realisations


def run(cmd, cwd=None):
    print("+", " ".join(cmd), flush=True)
    r = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       env=dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="passive"))
    if r.returncode != 0:
        sys.exit(f"failed ({r.returncode}): {' '.join(cmd)}\n{r.stdout[-4000:]}")


def lammps_projectile_z(log):
    """{step: z} from the deck's thermo lines (step time z vz)."""
    z, on = {}, False
    for line in open(log):
        w = line.split()
        if w[:2] == ["Step", "Time"]:
            on = True
        elif on and len(w) == 4 and w[0].isdigit():
            z[int(w[0])] = float(w[2])
        elif on and w[:1] == ["Loop"]:
            on = False
    return z


def compare_final_depth(exe, work, start, law_set, rest_steps, lz):
    """impactdem from the same start until rest (or rest_steps): its D, the
    depth at its time to rest t_r (docs/impact.md, "Rest"), or at its last
    step if it never rests; LAMMPS's depth at the step of t_r, from its own z
    and the same surface. Failures, if the two differ by more than DEPTH_BOUND."""
    with open(os.path.join(work, "rest.toml"), "w") as f:
        f.write(start + f'[impact]\nsteps = {rest_steps}\nsplash_time = 0.02\n[output]\ninterval = {100 * DT}\n')
    out = os.path.join(work, "rest")
    run([exe, "run", os.path.join(work, "rest.toml"), "-o", out, *law_set, "--threads", "1", "--quiet"])
    summary = json.load(open(os.path.join(out, "summary.json")))
    rows = {round(float(r["t"]) / DT): r for r in csv.DictReader(open(os.path.join(out, "series.csv")))}
    t_rest = summary["time_to_rest"]
    step = round(t_rest / DT) if t_rest is not None else max(rows)
    if step not in lz or step not in rows:
        return [f"no projectile z of both engines at step {step}"]
    depth = float(rows[step]["depth"])
    # depth = h_s − (z − R_p): from the same surface, LAMMPS's depth is depth + (z_impactdem − z_LAMMPS)
    lammps = depth + (float(rows[step]["projectile_z"]) - lz[step])
    print(f"final depth (step {step}, t = {step * DT:.4f} s{'' if t_rest is not None else ', NOT at rest'}): "
          f"impactdem {depth * 100:.4f} cm (summary {summary['final_depth'] * 100:.4f}), LAMMPS {lammps * 100:.4f} cm; "
          f"bound {DEPTH_BOUND * 100:.3f} cm (3 √2 × the seed sd)")
    if abs(depth - lammps) > DEPTH_BOUND:
        return [f"final depths differ by {abs(depth - lammps) * 100:.4f} cm (bound {DEPTH_BOUND * 100:.3f} cm)"]
    return []


def main():
    exe, lmp, src, work = sys.argv[1:5]
    law = sys.argv[5] if len(sys.argv) > 5 else "spring_dashpot"
    ranks = int(sys.argv[6]) if len(sys.argv) > 6 else 1
    rest_steps = int(sys.argv[7]) if len(sys.argv) > 7 else 0
    law_set, bed = LAWS[law]
    lmp_cmd = [lmp] if ranks == 1 else ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), lmp]
    spec = importlib.util.spec_from_file_location("cmp", os.path.join(src, "scripts", "lammps-crossrun-compare.py"))
    cmp = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(cmp)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    run([exe, "sweep", os.path.join(src, "sweeps", "quick-laws.toml"), "-o", work, "--bed", bed, "--quiet"])
    sets = [*law_set, "--set", f"impact.steps={STEPS}"]
    run([exe, "export-lammps", os.path.join(work, "beds", bed), "-o", os.path.join(work, "start.data"), "--scene",
         os.path.join(src, "scenes", "quick-impact.toml"), *sets, "--deck", os.path.join(work, "in.lmp"),
         "--dump-every", str(DUMP_EVERY)])
    if rest_steps > STEPS:  # on, in the same LAMMPS run, without the dump
        with open(os.path.join(work, "in.lmp"), "a") as f:
            f.write(f"undump          atoms\nrun             {rest_steps - STEPS}\n")
    run([*lmp_cmd, "-in", "in.lmp", "-log", "log.lammps", "-screen", "none"], cwd=work)
    start = '[bed]\nfrom_lammps = "start.data"\nskin = 0.2e-3\n[growth]\nsteps = 0\n[settle]\nsteps = 0\n[projectile]\n'
    with open(os.path.join(work, "from.toml"), "w") as f:
        f.write(start + f'[impact]\nsteps = {STEPS}\nsplash_time = 0.02\n'
                f'[output]\ninterval = {DUMP_EVERY * DT}\nvtk_every = {DUMP_EVERY}\n')
    run([exe, "run", os.path.join(work, "from.toml"), "-o", os.path.join(work, "from"), *law_set,
         "--threads", "1", "--quiet"])

    (lx, ly), failures = cmp.box_size(os.path.join(work, "start.data")), []
    print("step  largest [m]  median [m]  grains > 1e-9 m")
    for step in range(DUMP_EVERY, STEPS + 1, DUMP_EVERY):
        d = cmp.distances(os.path.join(work, "from"), os.path.join(work, "dump.atoms"), step, lx, ly)
        print(f"{step:5d}  {max(d):.3g}  {statistics.median(d):.3g}  {sum(1 for x in d if x > 1e-9)}")
        if step == 200 and not max(d) < 1e-9:
            failures.append(f"after 200 steps a grain differs by {max(d):.3g} m (bound 1e-9 m)")
    lz = lammps_projectile_z(os.path.join(work, "log.lammps"))
    worst, last = 0.0, None
    for row in csv.DictReader(open(os.path.join(work, "from", "series.csv"))):
        step = round(float(row["t"]) / DT)
        if step in lz:
            depth, dz = float(row["depth"]), float(row["projectile_z"]) - lz[step]
            last = (step, depth, depth + dz)  # LAMMPS's depth: the same surface, its own z
            if depth >= 1e-3:
                worst = max(worst, abs(dz) / depth)
    if last is None or last[0] != STEPS:
        failures.append("the projectile's series does not reach step %d" % STEPS)
    else:
        print(f"projectile depth at {STEPS * DT * 1e3:g} ms: impactdem {last[1] * 100:.4f} cm, "
              f"LAMMPS {last[2] * 100:.4f} cm; largest |Δz|/depth up to then {worst:.3g}")
    if not worst <= 0.01:
        failures.append(f"the projectile's depth differs by {worst:.3g} of itself (bound 0.01)")
    if rest_steps > STEPS:
        failures += compare_final_depth(exe, work, start, law_set, rest_steps, lz)
    for f in failures:
        print("FAIL:", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
