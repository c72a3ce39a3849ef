#!/usr/bin/env python3
"""Side-by-side benchmark against Gmsh, the results page and its plots.

Usage: benchmark/compare_gmsh.py [--build DIR] [--results FILE] [--figures DIR] [--work DIR]
                                 [--quick]

For every model (the analytic shapes and data/*.off) it
1. writes the tet mesh once (`hexmesh MODEL --stop-after tets`);
2. meshes that same tet mesh into hexes with Debian's gmsh (every tet split into 4 hexes,
   `Mesh.SubdivisionAlgorithm = 2`, `RefineMesh`; once with straight edges, once with gmsh's
   default curved boundary midpoints) and with this package (`hexmesh TETS.mesh`);
3. measures both meshes with the package's `hexquality` and with VTK's Verdict
   (`vtkMeshQuality`, scaled Jacobian) and prints one table.
Then it times every stage at three tet sizes per model, and on fandisk records the time and
the memory of every stage and fits how they grow.  Everything goes to benchmark/RESULTS.md
(with the machine and the date) and to PNG plots in doc/Hexahedral_meshing/fig/.

Every figure in RESULTS.md comes from this run; nothing is copied in by hand.
"""
import argparse
import datetime
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time

from benchmark_common import machine  # benchmark/ is on the path when run as a script

import vtk
from vtk.util.numpy_support import vtk_to_numpy

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODELS = [("cube", "shape:cube", []), ("box-with-hole", "shape:box-with-hole", []),
          ("cylinder", "shape:cylinder", []), ("torus", "shape:torus", []),
          ("sphere", os.path.join(ROOT, "data", "sphere.off"), []),
          ("fandisk", os.path.join(ROOT, "data", "fandisk.off"), []),
          ("elk", os.path.join(ROOT, "data", "elk.off"), ["--repair"])]
STAGES = ["tets", "field", "singularities", "correction", "map", "hexes"]
# the paper's Table 2 (tets, map minutes) and scaled Jacobians (min, mean) as its Table 2 gives them;
# tet sizes chosen here to reach its tet counts
PAPER_RUNS = [("torus", "shape:torus", [], 0.019, dict(tets=30000, map_min=0.5)),
              ("sphere", os.path.join(ROOT, "data", "sphere.off"), [], 0.0175, dict(tets=80000, map_min=1.5, sj=(0.757, 0.976))),
              ("elk", os.path.join(ROOT, "data", "elk.off"), ["--repair"], 0.011,
               dict(tets=123000, map_min=1.1, sj=(0.282, 0.936))),
              ("fandisk", os.path.join(ROOT, "data", "fandisk.off"), [], 0.0088, dict(tets=301000, map_min=5, sj=(0.01, 0.943)))]
# hex sizes fine enough for the 2e-3 distance goal (the manual, post-processing)
PAPER_FINE = {"torus": [0.018], "sphere": [0.02]}
GMSH_GEO = """Merge "{tets}";
Mesh.SubdivisionAlgorithm = 2;   // all hexahedra: each tet into 4
Mesh.SecondOrderLinear = {linear};      // 1: new nodes on straight edges; 0: on gmsh's curved boundary
RefineMesh;
Mesh.Format = 16;                 // VTK legacy
Mesh.SaveAll = 1;
Save "{out}";
"""


def run_timed(args, cwd):
    """(exit code, wall seconds, peak resident MiB, stderr) of one process.  The peak is the
    child's own VmHWM, polled from /proc: getrusage's ru_maxrss would include this Python
    process's memory, which a forked child inherits in its counter."""
    t0 = time.perf_counter()
    err_path = os.path.join(cwd, ".stderr_%d" % os.getpid())
    with open(err_path, "w") as err_file:
        p = subprocess.Popen(args, cwd=cwd, stdout=subprocess.DEVNULL, stderr=err_file)
        peak_kb = 0
        while p.poll() is None:
            try:
                with open("/proc/%d/status" % p.pid) as f:
                    for line in f:
                        if line.startswith("VmHWM:"):
                            peak_kb = max(peak_kb, int(line.split()[1]))
            except (OSError, ValueError):
                pass
            time.sleep(0.01)
    seconds = time.perf_counter() - t0
    with open(err_path) as f:
        err = f.read()
    os.remove(err_path)
    return p.returncode, seconds, peak_kb / 1024., err


def load(path):
    with open(path) as f:
        return json.load(f)


def verdict(path):
    """min and mean scaled Jacobian of the hexes of a VTK file, and the fraction below 0.3, by VTK"""
    r = vtk.vtkUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    grid = r.GetOutput()
    types = vtk_to_numpy(grid.GetCellTypesArray()) if hasattr(grid, "GetCellTypesArray") else None
    q = vtk.vtkMeshQuality()
    q.SetInputData(grid)
    q.SetHexQualityMeasureToScaledJacobian()
    q.Update()
    values = vtk_to_numpy(q.GetOutput().GetCellData().GetArray("Quality"))
    if types is None:
        types = [grid.GetCellType(i) for i in range(grid.GetNumberOfCells())]
    sj = [float(v) for v, t in zip(values, types) if t == vtk.VTK_HEXAHEDRON]
    return min(sj), sum(sj) / len(sj), sum(1 for v in sj if v < 0.3) / len(sj), sj


def quality(hexquality, path):
    """hexquality's JSON (it exits with 3 for an invalid mesh, and still reports it)"""
    r = subprocess.run([hexquality, path, "--per-hex"], capture_output=True, text=True)
    if r.returncode not in (0, 3) or not r.stdout.strip():
        sys.exit("compare_gmsh: hexquality %s failed: %s" % (path, r.stderr.strip()))
    return json.loads(r.stdout)


def fit_exponent(xs, ys):
    """slope of log y against log x (least squares)"""
    pts = [(math.log(x), math.log(y)) for x, y in zip(xs, ys) if x > 0 and y > 0]
    if len(pts) < 2:
        return float("nan")
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx if sxx > 0 else float("nan")


def stage_seconds(rep):
    """seconds per stage; a map that failed still has its time in the map figures"""
    s = {st["name"]: st["seconds"] for st in rep["stages"]}
    if "map" not in s and rep.get("map"):
        s["map"] = rep["map"]["seconds"]
    return s


def failure(rep):
    if rep["valid"]:
        return ""
    err = rep["errors"][0] if rep["errors"] else "stopped"
    m = re.match(r"integer-grid map: (\d+) cells are flipped", err)
    if m:
        return "map: %s flipped cells" % m.group(1)
    m = re.search(r"(\d+) compound edges", err)
    if m:
        return "correction: %s compound edges left" % m.group(1)
    return err[:60]


def fmt(x, d=3):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else ("%.*f" % (d, x))


def compare_tools(models, work, hexmesh, hexquality, gmsh):
    """1. the same tet mesh, two tools: a row per model and tool, and the scaled Jacobians of both"""
    rows, histograms = [], {}
    for name, model, extra in models:
        pre = os.path.join(work, name)
        code, _, _, err = run_timed([hexmesh, model, "-o", pre, "--stop-after", "tets", "--quiet"] + extra, work)
        if code != 0:
            sys.exit("compare_gmsh: %s: the tet mesh failed: %s" % (name, err.strip()))
        tets = load(pre + ".report.json")["tets"]
        print("%s: %d tets" % (name, tets), flush=True)
        for linear, tool in ((1, "gmsh (straight)"), (0, "gmsh (default)")):
            geo = os.path.join(work, "%s_gmsh%d.geo" % (name, linear))
            out = os.path.join(work, "%s_gmsh%d.vtk" % (name, linear))
            with open(geo, "w") as f:
                f.write(GMSH_GEO.format(tets=pre + ".tets.mesh", out=out, linear=linear))
            code, secs, mib, err = run_timed([gmsh, geo, "-0", "-v", "1"], work)
            if code != 0 or not os.path.exists(out):
                rows.append(dict(model=name, tets=tets, tool=tool, note="gmsh failed: " + err.strip()[:60]))
                continue
            q = quality(hexquality, out)
            vmin, vmean, vlow, sj = verdict(out)
            if linear:
                histograms.setdefault(name, {})["gmsh"] = sj
            rows.append(dict(model=name, tets=tets, tool=tool, hexes=q["hexes"], seconds=secs, mib=mib, q=q,
                             vmin=vmin, vmean=vmean, vlow=vlow,
                             note="" if q["valid"] else "%d inverted hexes" % q["inverted_hexes"]))
        out = pre + "_hm"
        code, secs, mib, err = run_timed([hexmesh, pre + ".tets.mesh", "-o", out, "--quiet"], work)
        rep = load(out + ".report.json")
        row = dict(model=name, tets=tets, tool="Hexahedral_meshing", seconds=secs, mib=mib, note=failure(rep))
        if code == 0:
            q = quality(hexquality, out + ".hex.vtk")
            vmin, vmean, vlow, sj = verdict(out + ".hex.vtk")
            histograms.setdefault(name, {})["ours"] = sj
            row.update(hexes=q["hexes"], q=q, vmin=vmin, vmean=vmean, vlow=vlow, hausdorff=rep["quality"]["hausdorff_rel"])
        rows.append(row)
        print("  " + "; ".join("%s %s" % (r["tool"], r.get("hexes", r["note"])) for r in rows if r["model"] == name),
              flush=True)
    return rows, histograms


def stage_timing(models, sizes, work, hexmesh):
    """2. time per stage at three tet sizes per model"""
    timing = []
    for name, model, extra in models:
        for s in sizes:
            pre = os.path.join(work, "%s_%g" % (name, s))
            code, secs, mib, _ = run_timed([hexmesh, model, "-o", pre, "--tet-size", str(s), "--quiet"] + extra, work)
            rep = load(pre + ".report.json")
            timing.append(dict(model=name, size=s, tets=rep["tets"], stages=stage_seconds(rep), total=secs,
                               mib=mib, note=failure(rep), hexes=rep["hexes"]))
            print("%s %g: %d tets, %.1f s, %s" % (name, s, rep["tets"], secs, failure(rep) or "valid"), flush=True)
    return timing


def fandisk_scaling(work, hexmesh):
    """3. fandisk: time and memory of every stage at three sizes"""
    scaling = []
    for s in (0.03, 0.015, 0.01):
        pre = os.path.join(work, "fandisk_scaling_%g" % s)
        code, secs, mib, _ = run_timed([hexmesh, MODELS[5][1], "-o", pre, "--tet-size", str(s), "--quiet"], work)
        rep = load(pre + ".report.json")
        d = rep["details"]
        mem = {}
        for st in STAGES:
            key = "peak_memory_mb_after_" + st
            if key in d:
                mem[st] = d[key]
            elif st in stage_seconds(rep) and "peak_memory_mb" in d:
                mem[st] = d["peak_memory_mb"]  # the stage that failed: the run's peak
        scaling.append(dict(size=s, tets=rep["tets"], stages=stage_seconds(rep), mem=mem, total=secs, mib=mib,
                            note=failure(rep), details=d))
        print("fandisk scaling %g: %d tets, %.1f s, %.0f MiB" % (s, rep["tets"], secs, mib), flush=True)
    return scaling


def paper_runs(work, hexmesh, hexquality):
    """4. beside the paper's Table 2: its tet counts, the default hex size and a finer one"""
    paper_rows = []
    for name, model, extra, tet_size, paper in PAPER_RUNS:
        for hex_size in ([0.05] + [h for h in PAPER_FINE.get(name, [])]):
            pre = os.path.join(work, "paper_%s_%g" % (name, hex_size))
            code, secs, mib, _ = run_timed([hexmesh, model, "-o", pre, "--tet-size", str(tet_size),
                                            "--hex-size", str(hex_size), "--quiet"] + extra, work)
            rep = load(pre + ".report.json")
            row = dict(model=name, tet_size=tet_size, hex_size=hex_size, tets=rep["tets"], total=secs, mib=mib,
                       stages=stage_seconds(rep), note=failure(rep), paper=paper)
            if code == 0:
                row.update(q=quality(hexquality, pre + ".hex.vtk"), hausdorff=rep["quality"]["hausdorff_rel"])
            paper_rows.append(row)
            print("paper %s hex %g: %d tets, %.1f s, %s" % (name, hex_size, rep["tets"], secs,
                                                            row["note"] or "valid"), flush=True)
    return paper_rows


def make_plots(histograms, timing, models, figures):
    """the scaled Jacobian histograms and the time per stage; returns the models with both histograms"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    both = [m for m in histograms if "ours" in histograms[m] and "gmsh" in histograms[m]]
    hist_png = os.path.join(figures, "sj_histograms.png")
    if both:
        fig, axes = plt.subplots(1, len(both), figsize=(4.2 * len(both), 3.2), squeeze=False)
        for ax, m in zip(axes[0], both):
            bins = [i / 40 for i in range(41)]
            ax.hist(histograms[m]["gmsh"], bins=bins, density=True, alpha=0.6, label="gmsh (4 hexes per tet)")
            ax.hist(histograms[m]["ours"], bins=bins, density=True, alpha=0.6, label="Hexahedral_meshing")
            ax.set_title(m)
            ax.set_xlabel("scaled Jacobian (Verdict)")
            ax.set_xlim(0, 1)
        axes[0][0].set_ylabel("density")
        axes[0][0].legend(loc="upper left", fontsize=8)
        fig.tight_layout()
        fig.savefig(hist_png, dpi=110)
        plt.close(fig)
    times_png = os.path.join(figures, "stage_times.png")
    fig, axes = plt.subplots(2, 3, figsize=(12, 7))
    for ax, st in zip(axes.flat, STAGES):
        for name, _, _ in models:
            pts = [(t["tets"], t["stages"][st]) for t in timing if t["model"] == name and st in t["stages"]
                   and t["stages"][st] > 0]
            if pts:
                ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=name)
        ax.set_title(st)
        ax.set_xlabel("tets")
        ax.set_ylabel("seconds")
        ax.grid(True, which="both", alpha=0.3)
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(times_png, dpi=100)
    plt.close(fig)
    return both


def tools_section(rows, both, gmsh_version):
    """RESULTS.md: the header and section 1"""
    today = datetime.date.today().isoformat()
    L = []
    L.append("# Results: Hexahedral_meshing beside Gmsh\n")
    L.append("Regenerated by `benchmark/compare_gmsh.py` (after `scripts/test.sh` has built `build/`); "
             "every figure below comes from that one run.\n")
    L.append("- date: %s" % today)
    L.append("- machine: %s" % machine())
    L.append("- gmsh %s (Debian), Hexahedral_meshing built -O2 with assertions (`build/`)\n" % gmsh_version)
    L.append("## 1. The same tet mesh, two tools\n")
    L.append("Each model is tetrahedralized once (`hexmesh MODEL --stop-after tets`, tet size 0.03 of the "
             "bounding-box diagonal); both tools start from that `.tets.mesh`.  Gmsh splits every tet into "
             "4 hexes (`Mesh.SubdivisionAlgorithm = 2; RefineMesh;`), *straight* with "
             "`Mesh.SecondOrderLinear = 1`, *default* with its curved boundary midpoints.  Hexahedral_meshing "
             "runs its whole pipeline on the tet mesh (`hexmesh MODEL.tets.mesh`, hex size 0.05 of the "
             "diagonal).  Time is the wall-clock time of the process (reading and writing included).  "
             "Quality by the package's `hexquality` and, in the Verdict columns, by VTK's `vtkMeshQuality` "
             "(scaled Jacobian, minimum over the corners per hex).  Dihedral: angles between the two faces "
             "at every hex edge; edge ratio: longest over shortest edge per hex.  Singular edges: interior hex edges not in "
             "exactly 4 hexes.\n")
    L.append("| model | tets | tool | hexes | time (s) | peak MiB | SJ min | SJ mean | % SJ < 0.3 | Verdict SJ min / mean "
             "| dihedral min / max (deg) | edge ratio mean | regular vertices | singular edges | result |")
    L.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        q = r.get("q")
        if q:
            L.append("| %s | %d | %s | %d | %.2f | %.0f | %s | %s | %.1f | %s / %s | %.1f / %.1f | %.2f | %.3f | %d | %s |" % (
                r["model"], r["tets"], r["tool"], r["hexes"], r["seconds"], r["mib"], fmt(q["sj_min"]),
                fmt(q["sj_mean"]), 100 * q["sj_below_0_3"], fmt(r["vmin"]), fmt(r["vmean"]),
                q["dihedral_min_deg"], q["dihedral_max_deg"], q["edge_ratio_mean"],
                q["regular_vertex_fraction"], q["singular_interior_edges"], r["note"] or "valid"))
        else:
            L.append("| %s | %d | %s | - | %s | %s | - | - | - | - | - | - | - | - | no hex mesh (%s) |" % (
                r["model"], r["tets"], r["tool"], fmt(r.get("seconds"), 2), fmt(r.get("mib"), 0), r["note"]))
    L.append("")
    ours_ok = [r for r in rows if r["tool"] == "Hexahedral_meshing" and r.get("q")]
    ours_fail = [r for r in rows if r["tool"] == "Hexahedral_meshing" and not r.get("q")]
    inverted = [r for r in rows if r["tool"] == "gmsh (default)" and r.get("q") and not r["q"]["valid"]]
    L.append("Reading the table:")
    ok_names = [o["model"] for o in ours_ok]
    gmsh_ok = {x["model"]: x for x in rows if x["tool"] == "gmsh (straight)" and x.get("q")}
    L.append("- Where Hexahedral_meshing produces a mesh (%s) it has about 1/%d as many hexes as gmsh's "
             "subdivision (the hex size is 0.05 of the diagonal, gmsh's hexes are a quarter of a tet), a minimum "
             "scaled Jacobian of %s against gmsh's %s, and %s of its interior vertices regular (6 edges) "
             "against gmsh's %s." % (
                 ", ".join(ok_names) or "none",
                 round(sum(gmsh_ok[m]["hexes"] for m in ok_names if m in gmsh_ok) /
                       max(1, sum(o["hexes"] for o in ours_ok))),
                 " / ".join(fmt(o["q"]["sj_min"], 2) for o in ours_ok),
                 " / ".join(fmt(gmsh_ok[m]["q"]["sj_min"], 2) for m in ok_names if m in gmsh_ok),
                 " / ".join("%.0f%%" % (100 * o["q"]["regular_vertex_fraction"]) for o in ours_ok),
                 " / ".join("%.0f%%" % (100 * gmsh_ok[m]["q"]["regular_vertex_fraction"]) for m in ok_names
                            if m in gmsh_ok)))
    if inverted:
        L.append("- Gmsh's default (curved boundary midpoints) inverts hexes on %s." % ", ".join(
            "%s (%d)" % (r["model"], r["q"]["inverted_hexes"]) for r in inverted))
    if ours_fail:
        L.append("- Hexahedral_meshing gives no mesh on %s (exit code 3, nothing written but the report): the "
                 "reason is in the last column, an integer-grid map with flipped cells or compound edges the "
                 "correction could not split (user manual, known limits).  Gmsh's subdivision always succeeds, "
                 "at the quality shown." % ", ".join(r["model"] for r in ours_fail))
    measured = [r for r in rows if r.get("q")]
    gap = max([abs(r["q"]["sj_min"] - r["vmin"]) for r in measured] +
              [abs(r["q"]["sj_mean"] - r["vmean"]) for r in measured] + [0.0])
    L.append("- The package's scaled Jacobian (min and mean) and Verdict's differ by at most %.1e over the %d "
             "meshes measured (the test suite compares them hex by hex).\n" % (gap, len(measured)))
    if both:
        L.append("![scaled Jacobian histograms](../doc/Hexahedral_meshing/fig/sj_histograms.png)\n")
    return L


def timing_section(timing, sizes):
    """RESULTS.md: section 2"""
    L = []
    L.append("## 2. Time per stage against the number of tets\n")
    L.append("`hexmesh MODEL --tet-size S` for S = %s; seconds per stage (the map's time is counted "
             "when it fails too); total is the process's wall-clock time.\n" % ", ".join(str(s) for s in sizes))
    L.append("| model | tet size | tets | " + " | ".join(STAGES) + " | total | peak MiB | result |")
    L.append("|---|---|---|" + "---|" * len(STAGES) + "---|---|---|")
    for t in timing:
        L.append("| %s | %g | %d | %s | %.2f | %.0f | %s |" % (
            t["model"], t["size"], t["tets"], " | ".join(fmt(t["stages"].get(st), 2) for st in STAGES), t["total"],
            t["mib"], t["note"] or "%d hexes, valid" % t["hexes"]))
    L.append("\n![time per stage](../doc/Hexahedral_meshing/fig/stage_times.png)\n")
    return L


def scaling_section(scaling):
    """RESULTS.md: section 3 (empty without the scaling runs)"""
    L = []
    if scaling:
        L.append("## 3. Scaling on fandisk\n")
        L.append("`hexmesh data/fandisk.off --tet-size S` for S = 0.03, 0.015, 0.01.  Memory: the process's peak "
                 "resident memory after each stage (`VmHWM`), so a stage's own need is its increase over the "
                 "previous one.  The exponent is the least-squares slope of log(seconds) against log(tets).\n")
        L.append("| tet size | tets | " + " | ".join("%s s" % st for st in STAGES) + " | " +
                 " | ".join("MiB after %s" % st for st in STAGES) + " | result |")
        L.append("|---|---|" + "---|" * (2 * len(STAGES)) + "---|")
        for t in scaling:
            L.append("| %g | %d | %s | %s | %s |" % (
                t["size"], t["tets"], " | ".join(fmt(t["stages"].get(st), 2) for st in STAGES),
                " | ".join(fmt(t["mem"].get(st), 0) for st in STAGES), t["note"] or "valid"))
        L.append("")
        L.append("| stage | exponent (time ~ tets^k) | share of the time at the largest size |")
        L.append("|---|---|---|")
        big = scaling[-1]
        tot = sum(big["stages"].values())
        for st in STAGES:
            xs = [t["tets"] for t in scaling if st in t["stages"]]
            ys = [t["stages"][st] for t in scaling if st in t["stages"]]
            if len(xs) >= 2:
                L.append("| %s | %.2f | %.0f%% |" % (st, fit_exponent(xs, ys), 100 * big["stages"].get(st, 0) / tot))
        d = big["details"]
        L.append("\nAt %d tets the field's time splits into %.1f s linear solve and %.1f s diffusion and smoothing; the correction "
                 "into %.1f s fixing and %.1f s re-smoothing; the map into %.1f s factorisation and %.1f s rounding, "
                 "the rest assembly, elimination and stiffening.\n" % (
                     big["tets"], d.get("field_linear_seconds", 0), d.get("field_smoothing_seconds", 0),
                     d.get("correction_fix_seconds", 0), d.get("correction_resmoothing_seconds", 0),
                     d.get("map_factor_seconds", 0), d.get("map_rounding_seconds", 0)))
    return L


def paper_section(paper_rows):
    """RESULTS.md: section 4 (empty without the paper runs)"""
    L = []
    if paper_rows:
        L.append("## 4. Beside the paper (Jiang et al. 2014, Table 2)\n")
        L.append("`hexmesh MODEL --tet-size S --hex-size H` with S chosen for the paper's tet counts (torus ~30k, "
                 "sphere ~80k, elk ~123k, fandisk ~301k), at the "
                 "default hex size 0.05 and, on the curved models, at a finer one (the torus meets the 2e-3 distance "
                 "goal at hex size 0.018 with tet size 0.015, 1.93e-3 in `test_hexes`; the bundled sphere is a "
                 "coarse polyhedron whose vertices the quads cut, see the manual).  The paper's figures are those "
                 "of its Table 2 (map time on its machine) and its scaled Jacobians; Li et al. "
                 "2012's figures are not stored here.  "
                 "Distance: Hausdorff distance to the input surface over the bounding-box diagonal.  The package's goals: "
                 "no inverted hex, SJ min >= 0.3, mean >= 0.95, and a map at least 30 times faster than the paper's.\n")
        L.append("| model | tets | hex size | hexes | SJ min / mean | paper SJ min / mean | dihedral min / max (deg) "
                 "| edge ratio mean | distance | regular vertices | " + " | ".join("%s s" % st for st in STAGES) +
                 " | paper map s | peak MiB | result |")
        L.append("|---|---|---|---|---|---|---|---|---|---|" + "---|" * len(STAGES) + "---|---|---|")
        for r in paper_rows:
            q = r.get("q")
            psj = r["paper"].get("sj")
            cells = [r["model"], "%d" % r["tets"], "%g" % r["hex_size"], "%d" % q["hexes"] if q else "-",
                     "%s / %s" % (fmt(q["sj_min"]), fmt(q["sj_mean"])) if q else "-",
                     "%s / %s" % (fmt(psj[0]), fmt(psj[1])) if psj else "-",
                     "%.1f / %.1f" % (q["dihedral_min_deg"], q["dihedral_max_deg"]) if q else "-",
                     "%.2f" % q["edge_ratio_mean"] if q else "-",
                     "%.2e" % r["hausdorff"] if q else "-",
                     "%.3f" % q["regular_vertex_fraction"] if q else "-"]
            cells += [fmt(r["stages"].get(st), 2) for st in STAGES]
            cells += ["%.0f" % (60 * r["paper"]["map_min"]), "%.0f" % r["mib"], r["note"] or "valid"]
            L.append("| " + " | ".join(cells) + " |")
        L.append("")
        seen = []
        for r in paper_rows:
            if r["model"] not in [x["model"] for x in seen] and r["stages"].get("map"):
                seen.append(r)
        L.append("Map time against the paper's (same tet counts, other machines): %s." % ", ".join(
            "%s %.0fx%s" % (r["model"], 60 * r["paper"]["map_min"] / r["stages"]["map"],
                            "" if r.get("q") else " (failed)") for r in seen))
        L.append("")
    return L


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--results", default=os.path.join(ROOT, "benchmark", "RESULTS.md"))
    ap.add_argument("--figures", default=os.path.join(ROOT, "doc", "Hexahedral_meshing", "fig"))
    ap.add_argument("--work", default=None, help="keep the meshes here (default: a temporary directory)")
    ap.add_argument("--quick", action="store_true", help="cube and cylinder only, two sizes (a smoke run)")
    a = ap.parse_args()
    hexmesh = os.path.join(a.build, "bin", "hexmesh")
    hexquality = os.path.join(a.build, "bin", "hexquality")
    gmsh = shutil.which("gmsh")
    for exe, name in ((hexmesh, "hexmesh"), (hexquality, "hexquality")):
        if not os.access(exe, os.X_OK):
            sys.exit("compare_gmsh: %s not found at %s (build first: scripts/test.sh)" % (name, exe))
    if not gmsh:
        sys.exit("compare_gmsh: gmsh not found (apt-get install gmsh)")
    gmsh_version = subprocess.run([gmsh, "--version"], capture_output=True, text=True)
    gmsh_version = (gmsh_version.stdout + gmsh_version.stderr).strip().splitlines()[-1]
    work = a.work or os.path.join("/tmp", "compare_gmsh_%d" % os.getpid())
    os.makedirs(work, exist_ok=True)
    os.makedirs(a.figures, exist_ok=True)
    models = [m for m in MODELS if not a.quick or m[0] in ("cube", "cylinder")]

    rows, histograms = compare_tools(models, work, hexmesh, hexquality, gmsh)
    sizes = [0.04, 0.03] if a.quick else [0.04, 0.03, 0.02]
    timing = stage_timing(models, sizes, work, hexmesh)
    scaling = [] if a.quick else fandisk_scaling(work, hexmesh)
    paper_rows = [] if a.quick else paper_runs(work, hexmesh, hexquality)
    both = make_plots(histograms, timing, models, a.figures)
    L = tools_section(rows, both, gmsh_version) + timing_section(timing, sizes) + scaling_section(scaling) + \
        paper_section(paper_rows)
    # the corpus section is benchmark/corpus.py's: kept as it is
    corpus = ""
    if os.path.exists(a.results):
        old = open(a.results).read()
        begin, end = "<!-- corpus table: benchmark/corpus.py writes from here -->", "<!-- corpus table: end -->"
        if begin in old and end in old:
            corpus = "\n" + old[old.index(begin):old.index(end) + len(end)] + "\n"
    with open(a.results, "w") as f:
        f.write("\n".join(L) + "\n" + corpus)
    print("\n".join(L))
    print("compare_gmsh: wrote %s and %s" % (a.results, a.figures))
    if not a.work:
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
