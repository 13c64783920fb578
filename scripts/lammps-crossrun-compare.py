#!/usr/bin/env python3
"""Largest and median distance between the grain positions of impactdem's
snapshot DIR/vtk/impact_<step>.vtp and LAMMPS's dump (id x y z) at the same
step, the minimum image taken in x and y (docs/validation.md "Same law, two
engines"). usage: lammps-crossrun-compare.py RUN_DIR DUMP STEP BOX_X BOX_Y"""
import math, re, statistics, struct, sys


def vtp_positions(path):
    """{id: (x, y, z)} of a .vtp of io/vtk_writer.cpp (raw appended, UInt64 block sizes)."""
    b = open(path, "rb").read()
    head = b[: b.index(b"<AppendedData")].decode()
    start = b.index(b"_", b.index(b"<AppendedData")) + 1
    offsets = dict(re.findall(r'Name="(\w+)"[^>]*offset="(\d+)"', head))

    def block(name, fmt):
        off = start + int(offsets[name])
        size = struct.unpack("<Q", b[off:off + 8])[0]
        return struct.unpack("<%d%s" % (size // struct.calcsize(fmt), fmt), b[off + 8:off + 8 + size])

    ids, pos = block("id", "i"), block("position", "d")
    return {ids[k]: pos[3 * k:3 * k + 3] for k in range(len(ids))}


def dump_positions(path, step):
    """{id − 1: (x, y, z)} of LAMMPS's custom dump "id x y z" at `step`."""
    lines = open(path).read().split("\n")
    for i, line in enumerate(lines):
        if line == "ITEM: TIMESTEP" and int(lines[i + 1]) == step:
            n = int(lines[i + 3])
            return {int(w[0]) - 1: tuple(map(float, w[1:4])) for w in (l.split() for l in lines[i + 9:i + 9 + n])}
    sys.exit(f"no step {step} in {path}")


def box_size(data):
    """(Lx, Ly) of a LAMMPS data file's xlo xhi / ylo yhi lines."""
    size = {}
    for line in open(data):
        w = line.split()
        if len(w) == 4 and w[2:] in (["xlo", "xhi"], ["ylo", "yhi"]):
            size[w[2]] = float(w[1]) - float(w[0])
    return size["xlo"], size["ylo"]


def distances(run, dump, step, lx, ly):
    """Each grain's distance between the two engines at `step`, the minimum image taken in x and y."""
    a, b = vtp_positions(f"{run}/vtk/impact_{step:07d}.vtp"), dump_positions(dump, step)

    def dist(p, q):
        d = [p[c] - q[c] for c in range(3)]
        d[0] -= lx * round(d[0] / lx)
        d[1] -= ly * round(d[1] / ly)
        return math.sqrt(sum(x * x for x in d))

    return [dist(a[k], b[k]) for k in a]


def main():
    run, dump, step, lx, ly = sys.argv[1], sys.argv[2], int(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
    ds = distances(run, dump, step, lx, ly)
    print(f"step {step}: {len(ds)} grains, largest {max(ds):.3g} m, median {statistics.median(ds):.3g} m, "
          f"{sum(1 for x in ds if x > 1e-9)} above 1e-9 m")


if __name__ == "__main__":
    main()
