#!/usr/bin/env python3
"""The package's scaled Jacobian against VTK's Verdict (vtkMeshQuality), hex by hex.

Usage: test_verdict.py HEXQUALITY

Builds hex meshes with VTK (a jittered grid, randomly distorted hexes with a degenerate
one, an inverted grid, twisted hexes), writes them with VTK's own legacy writer (ASCII
and binary, file versions 4.2 and 5.1, so that the package's reader is exercised too),
runs `hexquality --per-hex` on each and compares with vtkMeshQuality: every value must
agree within 1e-9, and the package's inverted-hex count must match the signs VTK sees.
"""
import json
import math
import os
import random
import subprocess
import sys

import vtk

TOL = 1e-9
VERDICT_MAX = 1e30


def make_grid(hexes_pts):
    """vtkUnstructuredGrid from a list of hexes, each 8 (x, y, z) in VTK order."""
    points = vtk.vtkPoints()
    points.SetDataTypeToDouble()
    grid = vtk.vtkUnstructuredGrid()
    grid.SetPoints(points)
    for corners in hexes_pts:
        ids = []
        for p in corners:
            ids.append(points.InsertNextPoint(*p))
        cell = vtk.vtkHexahedron()
        for i, pid in enumerate(ids):
            cell.GetPointIds().SetId(i, pid)
        grid.InsertNextCell(cell.GetCellType(), cell.GetPointIds())
    return grid


UNIT = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]


def grid_hexes(n, jitter, rng, flip=False):
    pts = {}
    for i in range(n + 1):
        for j in range(n + 1):
            for k in range(n + 1):
                pts[(i, j, k)] = (i + rng.uniform(-jitter, jitter), j + rng.uniform(-jitter, jitter),
                                  k + rng.uniform(-jitter, jitter))
    hexes = []
    for i in range(n):
        for j in range(n):
            for k in range(n):
                c = [pts[(i + a, j + b, k + d)] for a, b, d in UNIT]
                if flip:  # top and bottom swapped: inverted everywhere
                    c = c[4:] + c[:4]
                hexes.append(c)
    return hexes


def distorted_hexes(count, amount, rng):
    hexes = []
    for _ in range(count):
        scale = rng.uniform(0.01, 100)
        hexes.append([tuple(scale * (x + rng.uniform(-amount, amount)) for x in p) for p in UNIT])
    collapsed = [list(p) for p in UNIT]
    collapsed[1] = collapsed[0]  # a zero-length edge: Verdict's 1e30
    hexes.append([tuple(p) for p in collapsed])
    return hexes


def twisted_hexes(count):
    hexes = []
    for t in range(count):
        angle = math.radians(170.0 * t / max(count - 1, 1))
        c = []
        for x, y, z in UNIT:
            if z == 1:
                x0, y0 = x - 0.5, y - 0.5
                x, y = (0.5 + x0 * math.cos(angle) - y0 * math.sin(angle),
                        0.5 + x0 * math.sin(angle) + y0 * math.cos(angle))
            c.append((x, y, z))
        hexes.append(c)
    return hexes


def vtk_scaled_jacobians(grid):
    q = vtk.vtkMeshQuality()
    q.SetInputData(grid)
    q.SetHexQualityMeasureToScaledJacobian()
    q.Update()
    arr = q.GetOutput().GetCellData().GetArray("Quality")
    return [arr.GetValue(i) for i in range(arr.GetNumberOfTuples())]


def write(grid, name, binary, version42):
    w = vtk.vtkUnstructuredGridWriter()
    w.SetFileName(name)
    w.SetInputData(grid)
    if binary:
        w.SetFileTypeToBinary()
    if version42 and hasattr(w, "SetFileVersion"):
        w.SetFileVersion(42)
    w.Write()


def main():
    hexquality = os.path.abspath(sys.argv[1])
    rng = random.Random(12345)
    cases = [
        ("grid_jitter", grid_hexes(5, 0.3, rng), False, True),
        ("distorted", distorted_hexes(300, 0.45, rng), True, False),
        ("inverted", grid_hexes(3, 0.1, rng, flip=True), True, True),
        ("twisted", twisted_hexes(35), False, False),
    ]
    failures = 0
    negatives_seen = 0
    for name, hexes, binary, v42 in cases:
        grid = make_grid(hexes)
        fname = "verdict_%s.vtk" % name
        write(grid, fname, binary, v42)
        ref = vtk_scaled_jacobians(grid)
        ours_file = "verdict_%s_ours.vtk" % name
        out = subprocess.run([hexquality, fname, "--per-hex", "--output", ours_file], capture_output=True, text=True)
        if out.returncode not in (0, 3):
            print("%s: hexquality failed (%d): %s" % (name, out.returncode, out.stderr))
            failures += 1
            continue
        ours = json.loads(out.stdout)["scaled_jacobian"]
        report = json.loads(out.stdout)
        if len(ours) != len(ref):
            print("%s: %d values, VTK has %d" % (name, len(ours), len(ref)))
            failures += 1
            continue
        worst = max(abs(a - b) for a, b in zip(ours, ref))
        bad = [i for i, (a, b) in enumerate(zip(ours, ref)) if not abs(a - b) <= TOL]
        for i in bad[:5]:
            print("%s: hex %d: ours %.17g, VTK %.17g" % (name, i, ours[i], ref[i]))
        failures += len(bad)
        # the package's inverted hexes are the ones VTK sees non-positive (or degenerate)
        vtk_inverted = sum(1 for v in ref if v <= 0 or v >= VERDICT_MAX)
        if report["inverted_hexes"] != vtk_inverted:
            print("%s: %d inverted hexes, VTK's signs say %d" % (name, report["inverted_hexes"], vtk_inverted))
            failures += 1
        # VTK reads the package's own VTK output back: same cells, same points, same values
        # (against what VTK reads from its own file: its ASCII writer rounds coordinates)
        def read(f):
            reader = vtk.vtkUnstructuredGridReader()
            reader.SetFileName(f)
            reader.Update()
            return reader.GetOutput()
        back, grid = read(ours_file), read(fname)
        same = back.GetNumberOfCells() == grid.GetNumberOfCells()
        for c in range(back.GetNumberOfCells() if same else 0):
            if back.GetCellType(c) != vtk.VTK_HEXAHEDRON:
                same = False
                break
            a, b = back.GetCell(c).GetPoints(), grid.GetCell(c).GetPoints()
            for k in range(8):
                if a.GetPoint(k) != b.GetPoint(k):
                    same = False
        sj = back.GetCellData().GetArray("scaled_jacobian")
        if not same or sj is None or abs(sj.GetValue(0) - ref[0]) > TOL:
            print("%s: VTK does not read the package's output back identically" % name)
            failures += 1
        negatives = sum(1 for v in ref if v < 0)
        negatives_seen += negatives
        print("%-12s %4d hexes  SJ min %.4f  negative %3d  max |ours - VTK| = %.3g"
              % (name, len(ref), min(ref), negatives, worst))
    if negatives_seen == 0:
        print("no inverted hex in the test set: the comparison would not test the sign")
        failures += 1
    inverted = [v for v in vtk_scaled_jacobians(make_grid(cases[2][1]))]
    if not all(v < 0 for v in inverted):
        print("the inverted grid is not inverted everywhere")
        failures += 1
    # the pipeline's own hex meshes: VTK must see no inverted hex, and the same minimum
    if len(sys.argv) > 2:
        hexmesh = os.path.abspath(sys.argv[2])
        # the last two at sizes fine enough for their curvature: there they must meet the
        # the package's quality goals (no inverted hex, SJ min >= 0.3 and mean >= 0.95 by VTK,
        # Hausdorff distance <= 2e-3 of the diagonal); at hex size 0.05 the torus has 5 hexes
        # around its tube and a chord error of 1.4e-2
        runs = (("shape:box-with-hole", [], False), ("shape:cylinder", ["--hex-size", "0.05"], False),
                ("shape:cylinder", ["--hex-size", "0.035"], True),
                ("shape:torus", ["--hex-size", "0.0175", "--tet-size", "0.015"], True))
        for k, (model, args, goals) in enumerate(runs):
            prefix = "verdict_pipeline_%d_%s" % (k, model.split(":")[1])
            out = subprocess.run([hexmesh, model, "-o", prefix, "--quiet"] + args, capture_output=True, text=True)
            if out.returncode != 0:
                print("%s: hexmesh failed (%d): %s" % (model, out.returncode, out.stderr))
                failures += 1
                continue
            reader = vtk.vtkUnstructuredGridReader()
            reader.SetFileName(prefix + ".hex.vtk")
            reader.Update()
            ref = vtk_scaled_jacobians(reader.GetOutput())
            with open(prefix + ".report.json") as f:
                rep = json.load(f)
            if not ref or min(ref) <= 0 or len(ref) != rep["hexes"]:
                print("%s: VTK sees %d hexes, min SJ %s" % (model, len(ref), min(ref) if ref else None))
                failures += 1
            elif abs(min(ref) - rep["quality"]["sj_min"]) > 1e-9:
                print("%s: SJ min %.17g, VTK %.17g" % (model, rep["quality"]["sj_min"], min(ref)))
                failures += 1
            if goals and ref:
                mean = sum(ref) / len(ref)
                if min(ref) < 0.3 or mean < 0.95 or rep["quality"]["hausdorff_rel"] > 2e-3:
                    print("%s %s: misses the goals: VTK SJ min %.4f mean %.4f, Hausdorff %.2e"
                          % (model, " ".join(args), min(ref), mean, rep["quality"]["hausdorff_rel"]))
                    failures += 1
            print("%-20s %-34s %5d hexes  VTK SJ min %.4f mean %.4f (report %.4f)  Hausdorff %.2e"
                  % (model, " ".join(args), len(ref), min(ref) if ref else float("nan"),
                     sum(ref) / len(ref) if ref else float("nan"), rep["quality"]["sj_min"],
                     rep["quality"]["hausdorff_rel"]))
    print("verdict comparison: %d failures" % failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
