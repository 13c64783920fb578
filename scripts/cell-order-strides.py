#!/usr/bin/env python3
"""How far apart in memory the engine's cell orders put neighbouring cells
(docs/performance.md, "Cell order").

For a grid of NX x NY x NZ cells (periodic in x and y, as engine/cell_grid.cpp)
and each candidate order, counts the pairs of neighbouring cells (the 13
forward neighbours of every cell of the 27-cell stencil) whose ranks in the
order differ by more than W grains (rank difference x grains per cell).

usage: scripts/cell-order-strides.py [NZ=115] [GRAINS_PER_CELL=1.57] [NX=34] [NY=34]
  (the paper's 7.5 cm box with a 2.2 mm cutoff is 34 x 34 cells; the dense
  207k bench bed is 115 layers high, the 20k tile 12)
"""
import sys

nz = int(sys.argv[1]) if len(sys.argv) > 1 else 115
per_cell = float(sys.argv[2]) if len(sys.argv) > 2 else 1.57
nx = int(sys.argv[3]) if len(sys.argv) > 3 else 34
ny = int(sys.argv[4]) if len(sys.argv) > 4 else 34
windows = (300, 1000, 3000, 7000, 20000)


def index(iz, iy, ix):
    return (iz * ny + iy) * nx + ix


def bricks(layers):
    """Bricks of `layers` z layers x two y rows x all x (z, then y, then x
    inside); a band's bricks in y order; bands from the floor up.
    layers >= nz: the two-row tiles over the whole height (the old order);
    layers = 1: layer by layer (the geometric index, the new order)."""
    rank, r, tiles = [0] * (nx * ny * nz), 0, max(1, ny // 2)
    for z0 in range(0, nz, layers):
        for s in range(tiles):
            for iz in range(z0, min(nz, z0 + layers)):
                for iy in range(ny * s // tiles, ny * (s + 1) // tiles):
                    for ix in range(nx):
                        rank[index(iz, iy, ix)] = r
                        r += 1
    return rank


def morton():
    cells = []
    for iz in range(nz):
        for iy in range(ny):
            for ix in range(nx):
                code = 0
                for b in range(8):
                    code |= ((ix >> b) & 1) << (3 * b) | ((iy >> b) & 1) << (3 * b + 1) | ((iz >> b) & 1) << (3 * b + 2)
                cells.append((code, index(iz, iy, ix)))
    cells.sort()
    rank = [0] * len(cells)
    for r, (_, c) in enumerate(cells):
        rank[c] = r
    return rank


def report(name, rank):
    over, total = [0] * len(windows), 0
    for iz in range(nz):
        for iy in range(ny):
            for ix in range(nx):
                a = rank[index(iz, iy, ix)]
                for dz in (0, 1):
                    if iz + dz >= nz:
                        continue
                    for dy in (-1, 0, 1):
                        for dx in (-1, 0, 1):
                            if dz == 0 and (dy, dx) <= (0, 0):
                                continue
                            b = rank[index(iz + dz, (iy + dy) % ny, (ix + dx) % nx)]
                            stride = abs(a - b) * per_cell
                            total += 1
                            for k, w in enumerate(windows):
                                over[k] += stride > w
    print("%-34s" % name + " ".join("%6.1f%%" % (100.0 * c / total) for c in over))


print("%-34s" % ("%d x %d x %d cells: order" % (nx, ny, nz)) + " ".join("%7s" % (">%d" % w) for w in windows))
report("two-row tiles, whole height (old)", bricks(1 << 30))
for layers in (1, 2, 4, 8):
    report("bricks of %d layer%s" % (layers, "s" if layers > 1 else " (new: layers)"), bricks(layers))
report("Morton", morton())
