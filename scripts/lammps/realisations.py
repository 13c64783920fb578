#!/usr/bin/env python3
"""Each engine's own realisations of the cross-run's impact (docs/lammps.md,
"The cross-run"): the projectile's start in the cross-run's data file moved
by k·1e-12 m in z; impactdem run to rest (rest.toml; D = its summary's
final_depth, the depth at its time to rest), LAMMPS (in.lmp, one run,
without its dump) for the steps of impactdem's unmoved run (the cross-run's
rest/), its D the depth at that run's time to rest t_r; the mean ± standard
error per engine.

usage: scripts/lammps/realisations.py IMPACTDEM LMP CROSSRUN_WORK_DIR OUT_DIR [K_IMPACTDEM [K_LAMMPS]]
(CROSSRUN_WORK_DIR: what tests/crossrun/lammps_crossrun.py … paper 1 40000 left)"""
import csv, json, math, os, re, statistics, subprocess, sys


def moved_start(src, dst, k, projectile_type="2"):
    lines = open(src).read().split("\n")
    for i, line in enumerate(lines):
        w = line.split()
        if len(w) >= 7 and w[1] == projectile_type and w[0].isdigit():
            w[6] = repr(float(w[6]) + k * 1e-12)
            lines[i] = " ".join(w)
    open(dst, "w").write("\n".join(lines))


def main():
    exe, lmp, xrun, out = sys.argv[1:5]
    k_i = int(sys.argv[5]) if len(sys.argv) > 5 else 7
    k_l = int(sys.argv[6]) if len(sys.argv) > 6 else 4
    os.makedirs(out, exist_ok=True)
    dt = 5e-6
    ref_rows = {round(float(r["t"]) / dt): r for r in csv.DictReader(open(os.path.join(xrun, "rest", "series.csv")))}
    steps = max(ref_rows)
    t_rest = json.load(open(os.path.join(xrun, "rest", "summary.json")))["time_to_rest"]
    at = round(t_rest / dt) if t_rest is not None else steps
    ref = ref_rows[at]
    deck = open(os.path.join(xrun, "in.lmp")).read()
    deck = re.sub(r"dump .*\ndump_modify .*\n", "", deck)
    deck = re.sub(r"run +\d+\n(undump +atoms\n)?(run +\d+\n)?", f"run             {steps}\n", deck)
    open(os.path.join(out, "in.lmp"), "w").write(deck)
    rest = open(os.path.join(xrun, "rest.toml")).read()
    open(os.path.join(out, "rest.toml"), "w").write(rest)
    d_i, d_l = [], []
    for k in range(max(k_i, k_l)):
        moved_start(os.path.join(xrun, "start.data"), os.path.join(out, "start.data"), k)
        if k < k_i:
            run_dir = os.path.join(out, f"impactdem-{k}")
            subprocess.run([exe, "run", os.path.join(out, "rest.toml"), "-o", run_dir, "--force", "--threads", "1",
                            "-q"], check=True, stderr=subprocess.DEVNULL)
            d_i.append(json.load(open(os.path.join(run_dir, "summary.json")))["final_depth"])
        if k < k_l:
            log = os.path.join(out, f"lammps-{k}.log")
            subprocess.run([lmp, "-in", "in.lmp", "-log", log, "-screen", "none"], cwd=out, check=True)
            z = [line.split() for line in open(log) if re.match(rf"^ +{at} ", line)][-1][2]
            # the same surface: D_LAMMPS = D_impactdem(unmoved) + (z_impactdem − z_LAMMPS)
            d_l.append(float(ref["depth"]) + float(ref["projectile_z"]) - float(z))
        print(f"k = {k}: impactdem {d_i[-1] * 100 if k < k_i else float('nan'):.4f} cm, "
              f"LAMMPS {d_l[-1] * 100 if k < k_l else float('nan'):.4f} cm", flush=True)
    for name, d in (("impactdem", d_i), ("LAMMPS", d_l)):
        print(f"{name}: D = {statistics.mean(d) * 100:.4f} ± {statistics.stdev(d) / math.sqrt(len(d)) * 100:.4f} cm "
              f"(sd {statistics.stdev(d) * 100:.4f}, N = {len(d)})")


if __name__ == "__main__":
    main()
