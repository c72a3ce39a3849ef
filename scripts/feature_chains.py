#!/usr/bin/env python3
"""How the field crosses each feature chain of a run: reads PREFIX.tets.mesh (feature edges,
reference 2 for the flat creases crossed by two hexes) and PREFIX.singularities.vtk, and
prints per chain (feature edges joined through every vertex with two of them, as the frame
field groups them) its edges, length, the angle between its sides' normals (mean, smallest,
largest), its free ends, whether it is two-hex, and how many of its edges are singular
surface edges of valence 1 and 3 after the field and after the correction.  A chain with
both singular and regular edges switches: a crease end.

Usage: python3 scripts/feature_chains.py PREFIX [--all]   (needs python3-vtk9 and numpy;
       without --all, only the chains that switch or are two-hex)
"""
import argparse

import numpy as np
from vtk.util.numpy_support import vtk_to_numpy

from flipped_clusters import read_medit, read_vtk  # scripts/ is on the path when run as a script


def singular_edges(path):
    """{stage: {frozenset of two rounded points: (surface, valence)}}"""
    g = read_vtk(path)
    cd = g.GetCellData()
    arrays = {cd.GetArrayName(i): vtk_to_numpy(cd.GetArray(i)) for i in range(cd.GetNumberOfArrays())}
    P = vtk_to_numpy(g.GetPoints().GetData())
    out = {0: {}, 1: {}}
    for c in range(g.GetNumberOfCells()):
        cell = g.GetCell(c)
        ids = [cell.GetPointId(k) for k in range(cell.GetNumberOfPoints())]
        for k in range(len(ids) - 1):
            key = frozenset((tuple(np.round(P[ids[k]], 5)), tuple(np.round(P[ids[k + 1]], 5))))
            out[int(arrays["stage"][c])][key] = (int(arrays["surface"][c]), int(arrays["valence"][c]))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("prefix")
    ap.add_argument("--all", action="store_true")
    a = ap.parse_args()
    V, T, E, ref = read_medit(a.prefix + ".tets.mesh", edge_references=True)
    sing = singular_edges(a.prefix + ".singularities.vtk")
    normals = {}
    for t in T:
        n = np.cross(V[t[1]] - V[t[0]], V[t[2]] - V[t[0]])
        n /= np.linalg.norm(n)
        for k in range(3):
            normals.setdefault(tuple(sorted((t[k], t[(k + 1) % 3]))), []).append(n)
    at = {}
    for i, (p, q) in enumerate(E):
        at.setdefault(p, []).append(i)
        at.setdefault(q, []).append(i)
    parent = list(range(len(E)))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for edges in at.values():
        if len(edges) == 2:
            x, y = find(edges[0]), find(edges[1])
            parent[max(x, y)] = min(x, y)
    chains = {}
    for i in range(len(E)):
        chains.setdefault(find(i), []).append(i)
    for root in sorted(chains):
        edges = chains[root]
        length = angle = 0.
        angles = []
        counts = {0: [0, 0], 1: [0, 0]}
        for i in edges:
            p, q = E[i]
            l = np.linalg.norm(V[p] - V[q])
            ns = normals.get(tuple(sorted((p, q))), [])
            ang = np.degrees(np.arccos(np.clip(ns[0].dot(ns[1]), -1, 1))) if len(ns) == 2 else 0.
            length += l
            angle += l * ang
            angles.append(ang)
            key = frozenset((tuple(np.round(V[p], 5)), tuple(np.round(V[q], 5))))
            for stage in (0, 1):
                s = sing[stage].get(key)
                if s and s[0] and s[1] in (1, 3):
                    counts[stage][0 if s[1] == 1 else 1] += 1
        two_hex = all(ref[i] == 2 for i in edges)
        switches = [0 < sum(counts[s]) < len(edges) for s in (0, 1)]
        if not (a.all or two_hex or any(switches)):
            continue
        ends = [tuple(np.round(V[v], 3)) for i in edges for v in E[i] if len(at[v]) == 1]
        print(f"chain of {len(edges)} edges, length {length:.3f}, angle mean {angle / max(length, 1e-300):.1f} "
              f"min {min(angles):.1f} max {max(angles):.1f}{' two-hex' if two_hex else ''}; free ends {ends}; "
              f"valence 1 / 3 edges: field {counts[0][0]} / {counts[0][1]}, corrected {counts[1][0]} / {counts[1][1]}"
              f"{'  SWITCHES' if any(switches) else ''}")


if __name__ == "__main__":
    main()
