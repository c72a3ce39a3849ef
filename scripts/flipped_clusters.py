#!/usr/bin/env python3
"""Where the integer-grid map failed: groups the flipped cells of PREFIX.map.vtk (written when
the map fails or after --stop-after map) into clusters of cells sharing a vertex, and prints
for each its size, centre, distance to the boundary and to the nearest open end of a feature
curve, and the nearest singular edge after correction (surface or interior, valence).  All
distances are relative to the bounding-box diagonal.  Also prints the vertices where a
feature curve's dihedral angle crosses 135 degrees (where its frames switch between one hex
and two on the crease; fandisk's remaining flipped cells start there, see the manual).

Usage: python3 scripts/flipped_clusters.py PREFIX     (needs python3-vtk9 and numpy)
"""
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def read_vtk(path):
    r = vtk.vtkUnstructuredGridReader()
    r.SetFileName(path)
    r.ReadAllScalarsOn()
    r.ReadAllVectorsOn()
    r.Update()
    return r.GetOutput()


def read_medit(path, edge_references=False):
    """Vertices, boundary triangles and feature edges of a Medit .mesh file (0-based), and
    the edges' references if asked (2: a flat crease crossed by two hexes)."""
    lines = open(path).read().split("\n")

    def block(name, k):
        if name not in lines:
            return np.zeros((0, k))
        i = lines.index(name)
        n = int(lines[i + 1])
        return np.array([[float(x) for x in l.split()[:k]] for l in lines[i + 2:i + 2 + n]]).reshape(-1, k)

    edges = block("Edges", 3).astype(int)
    out = (block("Vertices", 3), block("Triangles", 3).astype(int) - 1, edges[:, :2] - 1)
    return out + (edges[:, 2],) if edge_references else out


def crease_switches(V, T, E):
    """Feature-edge vertices where the dihedral angle crosses 135 degrees along a curve."""
    N = np.cross(V[T[:, 1]] - V[T[:, 0]], V[T[:, 2]] - V[T[:, 0]])
    N /= np.linalg.norm(N, axis=1)[:, None]
    around = {}
    for ti, t in enumerate(T):
        for k in range(3):
            around.setdefault(tuple(sorted((t[k], t[(k + 1) % 3]))), []).append(ti)
    dihedral = {}
    for a, b in E:
        ts = around.get(tuple(sorted((a, b))), [])
        if len(ts) == 2:
            dihedral[tuple(sorted((a, b)))] = 180 - np.degrees(np.arccos(np.clip(N[ts[0]].dot(N[ts[1]]), -1, 1)))
    adj = {}
    for a, b in E:
        adj.setdefault(a, []).append(b)
        adj.setdefault(b, []).append(a)
    out = []
    for v, nb in adj.items():
        if len(nb) == 2:
            d = [dihedral.get(tuple(sorted((v, w)))) for w in nb]
            if None not in d and (d[0] - 135) * (d[1] - 135) < 0:
                out.append(v)
    return out, [v for v, nb in adj.items() if len(nb) == 1]


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    prefix = sys.argv[1]
    mp = read_vtk(prefix + ".map.vtk")
    P = vtk_to_numpy(mp.GetPoints().GetData())
    orientation = vtk_to_numpy(mp.GetCellData().GetArray("orientation"))
    conn = vtk_to_numpy(mp.GetCells().GetData()).reshape(-1, 5)[:, 1:]
    # the map is exploded: corners with the same coordinates are one vertex
    ids = {}
    vid = np.array([ids.setdefault(p, len(ids)) for p in map(tuple, np.round(P, 10))])
    cv = vid[conn]
    flipped = np.where(orientation < 0)[0]
    parent = {c: c for c in flipped}

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    by_vertex = {}
    for c in flipped:
        for v in cv[c]:
            by_vertex.setdefault(v, []).append(c)
    for cs in by_vertex.values():
        for c in cs[1:]:
            parent[find(c)] = find(cs[0])
    clusters = {}
    for c in flipped:
        clusters.setdefault(find(c), []).append(c)

    sg = read_vtk(prefix + ".singularities.vtk")
    SP = vtk_to_numpy(sg.GetPoints().GetData())
    cd = sg.GetCellData()
    arr = {cd.GetArrayName(k): vtk_to_numpy(cd.GetArray(k)) for k in range(cd.GetNumberOfArrays())}
    idl = vtk.vtkIdList()
    mids = []
    for i in range(sg.GetNumberOfCells()):
        sg.GetCellPoints(i, idl)
        mids.append(SP[[idl.GetId(k) for k in range(idl.GetNumberOfIds())]].mean(0))
    mids = np.array(mids)
    after = arr["stage"] == 1 if (arr["stage"] == 1).any() else np.ones(len(mids), bool)

    V, T, E = read_medit(prefix + ".tets.mesh")
    diag = np.linalg.norm(V.max(0) - V.min(0))
    boundary = V[np.unique(T)]
    switches, ends = crease_switches(V, T, E)
    print("%d flipped cells in %d clusters; %d open feature-curve ends, %d crease switches at 135 deg"
          % (len(flipped), len(clusters), len(ends), len(switches)))
    for v in switches:
        print("  switch at vertex %d %s" % (v, np.round(V[v], 3)))
    for cs in sorted(clusters.values(), key=len, reverse=True):
        c = P[conn[cs].ravel()].mean(0)
        d = np.linalg.norm(mids - c, axis=1)
        d[~after] = np.inf
        j = int(np.argmin(d))
        d_end = np.linalg.norm(V[ends] - c, axis=1).min() / diag if ends else float("nan")
        d_switch = np.linalg.norm(V[switches] - c, axis=1).min() / diag if switches else float("nan")
        print("%4d cells at %s: boundary %.3f, open end %.3f, switch %.3f | nearest singular edge %.3f (%s, valence %d)"
              % (len(cs), np.round(c, 3), np.linalg.norm(boundary - c, axis=1).min() / diag, d_end, d_switch,
                 d[j] / diag, "surface" if arr["surface"][j] else "interior", arr["valence"][j]))


if __name__ == "__main__":
    main()
