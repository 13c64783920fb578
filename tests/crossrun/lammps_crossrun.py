#!/usr/bin/env python3
"""The bed-scale cross-run against LAMMPS (docs/validation.md, "Same law, two
engines"): the spring_dashpot law's quick bed of the study across laws
(sweeps/quick-laws.toml) and the quick reference projectile, started in both
engines from one LAMMPS data file and run 4000 steps (20 ms).
Checks: after 200 steps the largest grain position difference is below
1e-9 m; up to 20 ms the projectile's depth agrees within 1 % (wherever the
depth is at least 1 mm). Prints how the difference grows.
usage: lammps_crossrun.py IMPACTDEM LMP SOURCE_DIR WORK_DIR"""
import csv, importlib.util, os, shutil, statistics, subprocess, sys

LAW = 'contact={model="spring_dashpot", kn=745.73, kt=1000.0, restitution=0.5, mu=0.1}'
BED = "spring_dashpot-rho0200-s2013"
STEPS, DUMP_EVERY, DT = 4000, 200, 5e-6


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


def main():
    exe, lmp, src, work = sys.argv[1:5]
    spec = importlib.util.spec_from_file_location("cmp", os.path.join(src, "scripts", "lammps-crossrun-compare.py"))
    cmp = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(cmp)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    run([exe, "sweep", os.path.join(src, "sweeps", "quick-laws.toml"), "-o", work, "--bed", BED, "--quiet"])
    sets = ["--set", LAW, "--set", f"impact.steps={STEPS}"]
    run([exe, "export-lammps", os.path.join(work, "beds", BED), "-o", os.path.join(work, "start.data"), "--scene",
         os.path.join(src, "scenes", "quick-impact.toml"), *sets, "--deck", os.path.join(work, "in.lmp"),
         "--dump-every", str(DUMP_EVERY)])
    run([lmp, "-in", "in.lmp", "-log", "log.lammps", "-screen", "none"], cwd=work)
    with open(os.path.join(work, "from.toml"), "w") as f:
        f.write('[bed]\nfrom_lammps = "start.data"\nskin = 0.2e-3\n[growth]\nsteps = 0\n[settle]\nsteps = 0\n'
                f'[projectile]\n[impact]\nsteps = {STEPS}\nsplash_time = 0.02\n'
                f'[output]\ninterval = {DUMP_EVERY * DT}\nvtk_every = {DUMP_EVERY}\n')
    run([exe, "run", os.path.join(work, "from.toml"), "-o", os.path.join(work, "from"), "--set", LAW,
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
            last = (step, depth, depth - dz)  # LAMMPS's depth: the same surface, its own z
            if depth >= 1e-3:
                worst = max(worst, abs(dz) / depth)
    if last is None or last[0] != STEPS:
        failures.append("the projectile's series does not reach step %d" % STEPS)
    else:
        print(f"projectile depth at {STEPS * DT * 1e3:g} ms: impactdem {last[1] * 100:.4f} cm, "
              f"LAMMPS {last[2] * 100:.4f} cm; largest |Δz|/depth up to then {worst:.3g}")
    if not worst <= 0.01:
        failures.append(f"the projectile's depth differs by {worst:.3g} of itself (bound 0.01)")
    for f in failures:
        print("FAIL:", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
