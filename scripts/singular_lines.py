#!/usr/bin/env python3
"""Lists the interior singular lines of a singularity graph (PREFIX.singularities.vtk): for
each polyline of interior singular edges, its valence, number of edges, length and both end
points, with how many singular edges meet there (deg) and how many of them are on the
surface (surf).  A line end with deg 1 and surf 0 ends at a boundary vertex on its own; an
end with surf > 0 sits on a singular surface curve (a crease) -- where fandisk's improper
ends are (see the manual, Integer-Grid Map).

Usage: python3 scripts/singular_lines.py PREFIX [--stage 0|1]   (1: after the correction;
needs python3-vtk9 and numpy: Debian's /usr/bin/python3)
"""
import argparse

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("prefix")
    ap.add_argument("--stage", type=int, default=1)
    a = ap.parse_args()
    r = vtk.vtkUnstructuredGridReader()
    r.SetFileName(a.prefix + ".singularities.vtk")
    r.ReadAllScalarsOn()
    r.Update()
    g = r.GetOutput()
    cd = g.GetCellData()
    arrays = {cd.GetArrayName(i): vtk_to_numpy(cd.GetArray(i)) for i in range(cd.GetNumberOfArrays())}
    P = vtk_to_numpy(g.GetPoints().GetData())
    key = lambda p: tuple(np.round(p, 6))  # the file repeats points per polyline
    edges = []
    for c in range(g.GetNumberOfCells()):
        if arrays["stage"][c] != a.stage:
            continue
        cell = g.GetCell(c)
        ids = [cell.GetPointId(k) for k in range(cell.GetNumberOfPoints())]
        for k in range(len(ids) - 1):
            edges.append((key(P[ids[k]]), key(P[ids[k + 1]]), int(arrays["surface"][c]), int(arrays["valence"][c])))
    around = {}
    for x, y, s, v in edges:
        around.setdefault(x, []).append((y, s, v))
        around.setdefault(y, []).append((x, s, v))
    used = set()
    lines = []
    for x, y, s, v in edges:
        if s or (x, y) in used:
            continue
        chain = [x, y]
        used.update({(x, y), (y, x)})
        for at_end in (True, False):
            while True:
                z = chain[-1] if at_end else chain[0]
                nxt = [w for (w, ws, _) in around[z] if not ws and (z, w) not in used]
                if len(around[z]) != 2 or len(nxt) != 1:
                    break
                used.update({(z, nxt[0]), (nxt[0], z)})
                if at_end:
                    chain.append(nxt[0])
                else:
                    chain.insert(0, nxt[0])
        lines.append((chain, v))
    def end(z):
        return "(%.3f %.3f %.3f) deg %d surf %d" % (z + (len(around[z]), sum(1 for (_, ws, _) in around[z] if ws)))
    print("%d interior singular lines (stage %d)" % (len(lines), a.stage))
    for chain, v in lines:
        length = sum(np.linalg.norm(np.subtract(chain[i], chain[i + 1])) for i in range(len(chain) - 1))
        print("valence %d, %d edges, length %.3f: %s  ->  %s" % (v, len(chain) - 1, length, end(chain[0]), end(chain[-1])))


if __name__ == "__main__":
    main()
