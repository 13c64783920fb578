#!/usr/bin/env python3
"""Crash and full-disk injection at every write, fsync and rename
(docs/reliability.md, "Crash and full-disk injection").

For each scenario (a bed + impact run, a two-case sweep; tests/crash/) the
harness runs the command once uninterrupted (the reference), counts its
write, fsync and rename system calls under strace, and then, for every
injection point — the N-th call of one of them —

  kill:   the process is killed (SIGKILL) on entering that call; the kill is
          proven (the process died of SIGKILL); the same command is run
          again with --resume (a run) or as it was (a sweep), and every
          output must equal the reference's bytes;
  enospc: that call and every later write (or fsync) fail with ENOSPC, as a
          full disk does; the run must fail with an error naming the cause
          (or, for a write to stdout/stderr, go on), leave no JSON file that
          does not parse and no CSV with half a line; after "space is
          freed" the same command completes to the reference's bytes.

Compared: every regular file, but provenance.json (wall times), ledger.txt
and logs/ (times and pids), locks, and summary.json's wall_seconds and
particle_steps_per_second. Nothing else may differ, no file may be missing
or left over (a temporary included).

    scripts/crash-harness.py IMPACTDEM [--work DIR] [--scenario run|sweep|all]
                             [--mode kill|enospc|all] [--every K] [--jobs J]

--every K runs every K-th point of each call (the first and last always):
CI runs a bounded sample, `--every 1` the whole set. Exit status 0 when
every point passed; the counts are printed per scenario and mode.
"""
import argparse
import concurrent.futures
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CRASH = os.path.join(ROOT, "tests", "crash")
CALLS = ["write", "fsync", "rename"]
WALL_FIELDS = ("wall_seconds", "particle_steps_per_second", "bed_dir")


def command(exe, scenario, resume):
    """The command, run in its work directory: paths relative to it, since
    the scene's path is recorded (run.json, checkpoints)."""
    if scenario == "run":
        cmd = [exe, "run", "impact.toml", "-o", "out", "--threads", "1", "-q"]
        return cmd + ["--resume"] if resume else cmd
    return [exe, "sweep", "sweep.toml", "-o", "out", "--threads", "1", "--quiet"]


def prepare(work):
    os.makedirs(work, exist_ok=True)
    for name in ("impact.toml", "sweep.toml"):
        shutil.copy(os.path.join(CRASH, name), os.path.join(work, name))


def run(cmd, work, strace=None, log=None):
    full = (["strace", "-f", "-qq", "-y", "-s", "400", "-o", log] + strace + ["--"] if strace is not None else []) + cmd
    p = subprocess.run(full, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace",
                       env=dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="passive"))
    return p.returncode, p.stdout


def outputs(out_dir):
    """{relative path: bytes} of the compared files."""
    files = {}
    for base, dirs, names in os.walk(out_dir):
        rel_base = os.path.relpath(base, out_dir)
        if rel_base.split(os.sep)[0] == "logs":
            continue
        for n in names:
            if n in ("provenance.json", "ledger.txt") or n.endswith(".lock"):
                continue
            rel = os.path.normpath(os.path.join(rel_base, n))
            with open(os.path.join(base, n), "rb") as f:
                data = f.read()
            if n == "summary.json":
                j = json.loads(data)
                for k in WALL_FIELDS:
                    j.pop(k, None)
                data = json.dumps(j, sort_keys=True).encode()
            files[rel] = data
    return files


def differences(ref, got):
    d = sorted(set(ref) ^ set(got))
    d += sorted(k for k in set(ref) & set(got) if ref[k] != got[k])
    return d


def nothing_half_written(out_dir):
    """Files under their final names that a reader would take for whole but are not."""
    bad = []
    for base, _, names in os.walk(out_dir):
        for n in names:
            p = os.path.join(base, n)
            if n.startswith("."):
                continue  # a temporary: never read
            with open(p, "rb") as f:
                data = f.read()
            if n.endswith(".json"):
                try:
                    json.loads(data)
                except ValueError:
                    bad.append(p)
            elif n.endswith(".csv") and data and not data.endswith(b"\n"):
                bad.append(p)
    return bad


def count_calls(exe, scenario, work):
    prepare(work)
    log = os.path.join(work, "count.strace")
    rc, out = run(command(exe, scenario, False), work, ["-e", "trace=" + ",".join(CALLS)], log)
    if rc != 0:
        sys.exit(f"crash-harness: the reference {scenario} failed:\n{out}")
    counts = {c: 0 for c in CALLS}
    with open(log) as f:
        for line in f:
            m = re.match(r"\d+\s+(\w+)\(", line)
            if m and m.group(1) in counts:
                counts[m.group(1)] += 1
    return counts, outputs(os.path.join(work, "out"))


def injected_call(log):
    """The call the injection hit, as strace printed it (fd with its path)."""
    with open(log) as f:
        for line in f:
            if "INJECTED" in line or "killed by SIGKILL" in line or "= ?" in line:
                return line.strip()[:200]
    return "(no injected call found)"


def names_the_cause(output, log):
    """Whether the run said "No space left on device" on stderr: in its
    output, or — the disk being "full", its writes to stderr fail too — in
    what it tried to write there (the strace log)."""
    if "No space left on device" in output:
        return True
    with open(log, errors="replace") as f:
        return any(re.search(r"write\(2<[^>]*>, \".*No space left on device", line) for line in f)


def one_point(exe, scenario, mode, call, n, ref, scratch):
    work = tempfile.mkdtemp(prefix=f"{scenario}-{mode}-{call}{n}-", dir=scratch)
    prepare(work)
    log = os.path.join(work, "inject.strace")
    if mode == "kill":
        inject = ["-e", f"trace={call}", "-e", f"inject={call}:signal=KILL:when={n}"]
    else:
        inject = ["-e", f"trace={call}", "-e", f"inject={call}:error=ENOSPC:when={n}+"]
    rc, out = run(command(exe, scenario, False), work, inject, log)
    where = f"{scenario} {mode} at {call} #{n}"
    problems = []
    if mode == "kill":
        if rc not in (-9, 137):
            problems.append(f"not killed (exit {rc}): {out[-300:]}")
    else:
        hit = injected_call(log)
        to_terminal = re.search(r"\((1|2)<", hit) is not None
        if rc == 0 and not to_terminal:
            problems.append(f"a failed {call} went unnoticed: exit 0 ({hit})")
        if rc != 0 and not names_the_cause(out, log):
            problems.append(f"the error does not name the cause: {out[-300:]}")
        problems += [f"half-written file {p}" for p in nothing_half_written(os.path.join(work, "out"))]
    rc2, out2 = run(command(exe, scenario, True), work)
    if rc2 != 0:
        problems.append(f"the rerun failed (exit {rc2}): {out2[-400:]}")
    else:
        diff = differences(ref, outputs(os.path.join(work, "out")))
        if diff:
            problems.append("outputs differ from the uninterrupted run's: " + ", ".join(diff[:8]))
    if not problems:
        shutil.rmtree(work, ignore_errors=True)
    return where, problems


def points(counts, every):
    for call in CALLS:
        total = counts[call]
        ns = sorted(set(list(range(1, total + 1, every)) + ([total] if total else [])))
        for n in ns:
            yield call, n


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("impactdem")
    ap.add_argument("--work", default=None)
    ap.add_argument("--scenario", choices=["run", "sweep", "all"], default="all")
    ap.add_argument("--mode", choices=["kill", "enospc", "all"], default="all")
    ap.add_argument("--every", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    a = ap.parse_args()
    if shutil.which("strace") is None:
        sys.exit("crash-harness: strace is not installed (scripts/setup-ci-deps.sh installs it)")
    exe = os.path.abspath(a.impactdem)
    scratch = a.work or tempfile.mkdtemp(prefix="impactdem-crash-")
    os.makedirs(scratch, exist_ok=True)
    failed = 0
    for scenario in (["run", "sweep"] if a.scenario == "all" else [a.scenario]):
        counts, ref = count_calls(exe, scenario, os.path.join(scratch, f"ref-{scenario}"))
        for mode in (["kill", "enospc"] if a.mode == "all" else [a.mode]):
            todo = list(points(counts, a.every))
            with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
                results = list(pool.map(lambda p: one_point(exe, scenario, mode, p[0], p[1], ref, scratch), todo))
            bad = [(w, p) for w, p in results if p]
            for w, p in bad:
                print(f"FAIL {w}: " + "; ".join(p))
            failed += len(bad)
            calls = ", ".join(f"{counts[c]} {c}" for c in CALLS)
            print(f"crash-harness: {scenario} ({calls}), {mode}: {len(todo) - len(bad)}/{len(todo)} points passed"
                  + (f" (every {a.every}th)" if a.every > 1 else ""), flush=True)
    if not failed and a.work is None:
        shutil.rmtree(scratch, ignore_errors=True)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
