#!/usr/bin/env python3
"""The whole pipeline on every model: one table of where each one gets to.

Usage: benchmark/corpus.py [--build BUILD] [--timeout S] [--models a,b,...] [--jobs N]
                           [--results FILE] [--work DIR] [--tet-sizes S1,S2,...]
                           [-- hexmesh options]

Runs `hexmesh` at its default options (plus any options given after `--`) on every
model of data/ and data/corpus/ (`--repair` for the models that need it) and on the
analytic shapes, each under a time limit, and prints one table: model, tets, feature
edges, crease ends, pinned cells, flipped cells of the continuous map and after
rounding, hexes, scaled Jacobian min / mean by VTK's Verdict (vtkMeshQuality, on the
written PREFIX.hex.vtk), Hausdorff distance, seconds, peak MiB, and the result or the
reason the run stopped.  The table replaces the corpus section of benchmark/RESULTS.md
(between its corpus markers), with the date, the machine and the command.

With --tet-sizes, every model runs once per tet size instead, and the table says at which
sizes it gives a valid mesh (else the flipped cells after rounding, or the stage that
stopped it): a field's singular lines change with the tet mesh, so one run per model
tells a change that helps from one that moved a model across its threshold by chance.
That table replaces the robustness section of RESULTS.md (between its robustness markers).

Needs a build (scripts/test.sh or scripts/demo.sh) and Debian's python3-vtk9; run it with
/usr/bin/python3 if another python3 comes first in PATH.
"""
import argparse
import datetime
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time

from benchmark_common import machine  # benchmark/ is on the path when run as a script

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BEGIN = "<!-- corpus table: benchmark/corpus.py writes from here -->"
END = "<!-- corpus table: end -->"
SWEEP_BEGIN = "<!-- robustness table: benchmark/corpus.py --tet-sizes writes from here -->"
SWEEP_END = "<!-- robustness table: end -->"

# surfaces with self-intersections: refused without --repair (exit 2, the message says so);
# femur's sheets come within 1e-4 of the diagonal of each other, far below any tet size, so
# only an envelope keeps a tet mesh's topology equal to its surface's
NEEDS_REPAIR = {"elk", "bull", "camel", "femur"}
SHAPES = ["cube", "box-with-hole", "cylinder", "torus", "ridge", "bent-tube"]


def models():
    """(name, path relative to the repository root, where hexmesh runs)"""
    out = [("shape:" + s, "shape:" + s) for s in SHAPES]
    for folder in ("data", os.path.join("data", "corpus")):
        for f in sorted(os.listdir(os.path.join(ROOT, folder))):
            if f.endswith(".off"):
                out.append((f[:-4], os.path.join(folder, f)))
    return out


def run(cmd, timeout):
    """Runs cmd; returns (exit code or None on timeout, seconds, peak MiB of the process)."""
    start = time.monotonic()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, start_new_session=True, cwd=ROOT)
    timer = threading.Timer(timeout, lambda: os.killpg(p.pid, signal.SIGKILL))
    timer.start()
    _, status, usage = os.wait4(p.pid, 0)
    timer.cancel()
    seconds = time.monotonic() - start
    p.returncode = os.waitstatus_to_exitcode(status)
    stderr = p.stderr.read().decode(errors="replace")
    p.stderr.close()
    timed_out = os.WIFSIGNALED(status) and os.WTERMSIG(status) == signal.SIGKILL and seconds >= timeout
    return (None if timed_out else p.returncode), seconds, usage.ru_maxrss / 1024.0, stderr


def verdict(vtk_file):
    """Scaled Jacobian min / mean by VTK's Verdict, computed in a child process: VTK loaded
    here would be counted in the resident size of every hexmesh forked after it."""
    out = subprocess.run([sys.executable, os.path.abspath(__file__), "--verdict", vtk_file],
                         capture_output=True, text=True)
    if out.returncode != 0 or not out.stdout.strip():
        return None
    lo, mean = out.stdout.split()
    return float(lo), float(mean)


def verdict_here(vtk_file):
    import vtk
    r = vtk.vtkUnstructuredGridReader()
    r.SetFileName(vtk_file)
    r.Update()
    q = vtk.vtkMeshQuality()
    q.SetInputData(r.GetOutput())
    q.SetHexQualityMeasureToScaledJacobian()
    q.Update()
    a = q.GetOutput().GetCellData().GetArray("Quality")
    values = [a.GetValue(i) for i in range(a.GetNumberOfTuples())]
    if not values:
        return None
    return min(values), sum(values) / len(values)


def short_reason(report, stderr, code):
    """The stage a failed run stopped at and why, in one short line."""
    if report is None:
        first = stderr.strip().splitlines()[0] if stderr.strip() else "no report"
        return "exit %s: %s" % (code, first[:160])
    done = [s["name"] for s in report.get("stages", [])]
    order = ["tets", "field", "singularities", "correction", "map", "hexes"]
    stage = next((s for s in order if s not in done), "hexes")
    err = report["errors"][0] if report.get("errors") else "exit %s" % code
    err = re.sub(r"^integer-grid map: ", "", err)
    sentence = err.split("; ")[0]
    return "%s: %s" % (stage, sentence[:170])


def detail(report, name):
    if not report:
        return None
    return report.get("details", {}).get(name)


def fmt_int(x):
    return "-" if x is None else "%d" % x


def one(name, path, a, work, extra, tag=""):
    prefix = os.path.join(work, name.replace("shape:", "") + tag)
    cmd = [a.hexmesh, path, "-o", prefix, "--quiet"] + extra
    if name in NEEDS_REPAIR:
        cmd.append("--repair")
    for f in (prefix + ".report.json", prefix + ".hex.vtk"):
        if os.path.exists(f):
            os.remove(f)
    code, seconds, mib, stderr = run(cmd, a.timeout)
    report = None
    if os.path.exists(prefix + ".report.json"):
        with open(prefix + ".report.json") as f:
            report = json.load(f)
    row = {"model": name, "code": code, "seconds": seconds, "mib": mib, "repair": name in NEEDS_REPAIR}
    # the process's own peak (VmHWM) when it wrote a report, else what wait4 saw
    if detail(report, "peak_memory_mb") is not None:
        row["mib"] = detail(report, "peak_memory_mb")
    row["tets"] = report.get("tets") if report else None
    row["features"] = detail(report, "tet_feature_edges")
    row["crease_ends"] = detail(report, "crease_ends_after_correction")
    row["pinned"] = detail(report, "map_pinned_cells")
    row["flipped_continuous"] = detail(report, "map_flipped_cells_continuous")
    volume, target = detail(report, "map_continuous_volume"), detail(report, "map_target_volume")
    row["volume"] = 100. * volume / target if volume is not None and target else None
    row["flipped"] = report["map"]["flipped_cells"] if report and report.get("map") else None
    row["hexes"] = report.get("hexes") if report else None
    q = report.get("quality") if report else None
    row["hausdorff"] = q["hausdorff_rel"] if q else None
    row["verdict"] = None
    if code == 0 and report and report.get("valid") and os.path.exists(prefix + ".hex.vtk"):
        row["verdict"] = verdict(prefix + ".hex.vtk")
        row["result"] = "valid"
    elif code is None:
        row["result"] = "time limit (%d s)" % a.timeout
    else:
        row["result"] = short_reason(report, stderr, code)
    return row


def table(rows):
    L = ["| model | tets | feature edges | crease ends | pinned | flipped (continuous) "
         "| volume (continuous, %) | flipped (rounded) | hexes | Verdict SJ min / mean | Hausdorff (1e-3 diag) | seconds | peak MiB | result |",
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        v = r["verdict"]
        L.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %.1f | %.0f | %s |" % (
            r["model"] + (" (`--repair`)" if r["repair"] else ""), fmt_int(r["tets"]), fmt_int(r["features"]),
            fmt_int(r["crease_ends"]), fmt_int(r["pinned"]), fmt_int(r["flipped_continuous"]),
            "%.0f" % r["volume"] if r["volume"] is not None else "-", fmt_int(r["flipped"]), fmt_int(r["hexes"]),
            "%.3f / %.3f" % v if v else "-",
            "%.2f" % (1e3 * r["hausdorff"]) if r["hausdorff"] is not None and v else "-",
            r["seconds"], r["mib"], r["result"].replace("|", "/")))
    valid = sum(1 for r in rows if r["result"] == "valid")
    L.append("")
    L.append("Valid: %d of %d models." % (valid, len(rows)))
    return L


def sweep_cell(r):
    if r["result"] == "valid":
        return "valid"
    if r["flipped"] is not None:
        return "%d flipped" % r["flipped"]
    return r["result"].split(":")[0].replace("|", "/")


def sweep_table(names, sizes, rows):
    """rows[(name, size)]: one row per model, one column per tet size, and the count"""
    L = ["| model | " + " | ".join("tet size %g" % s for s in sizes) + " | valid |",
         "|---|" + "---|" * len(sizes) + "---|"]
    total = 0
    for n in names:
        cells = [sweep_cell(rows[(n, s)]) for s in sizes]
        k = sum(1 for c in cells if c == "valid")
        total += k
        L.append("| %s | %s | %d of %d |" % (n + (" (`--repair`)" if n in NEEDS_REPAIR else ""), " | ".join(cells),
                                             k, len(sizes)))
    L.append("")
    L.append("Valid: %d of %d runs." % (total, len(names) * len(sizes)))
    return L


def write_results(path, lines, begin=BEGIN, end=END):
    text = open(path).read() if os.path.exists(path) else ""
    block = begin + "\n" + "\n".join(lines) + "\n" + end
    if begin in text and end in text:
        text = text[:text.index(begin)] + block + text[text.index(end) + len(end):]
    else:
        text = text.rstrip("\n") + "\n\n" + block + "\n"
    with open(path, "w") as f:
        f.write(text)


def main():
    argv = sys.argv[1:]
    if argv[:1] == ["--verdict"]:
        v = verdict_here(argv[1])
        if v:
            print("%.17g %.17g" % v)
        return
    extra = []
    if "--" in argv:
        extra = argv[argv.index("--") + 1:]
        argv = argv[:argv.index("--")]
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--timeout", type=float, default=300, help="seconds per model (default 300)")
    ap.add_argument("--models", default="", help="comma-separated names (default: all)")
    ap.add_argument("--jobs", type=int, default=1, help="models run at once (default 1: timings alone)")
    ap.add_argument("--results", default=os.path.join(ROOT, "benchmark", "RESULTS.md"),
                    help="file whose corpus section is replaced ('' for none)")
    ap.add_argument("--work", default="", help="keep the outputs in this folder")
    ap.add_argument("--tet-sizes", default="", help="comma-separated tet sizes: one run per model and size")
    a = ap.parse_args(argv)
    sizes = [float(x) for x in a.tet_sizes.split(",")] if a.tet_sizes else []
    a.hexmesh = os.path.join(os.path.abspath(a.build), "bin", "hexmesh")
    if not os.access(a.hexmesh, os.X_OK):
        sys.exit("corpus.py: %s not found (build first: scripts/test.sh)" % a.hexmesh)
    chosen = [m for m in models() if not a.models or m[0].replace("shape:", "") in a.models.split(",")
              or m[0] in a.models.split(",")]
    work = os.path.abspath(a.work or tempfile.mkdtemp(prefix="hm_corpus_"))
    os.makedirs(work, exist_ok=True)
    runs = [(name, path, s) for name, path in chosen for s in sizes] if sizes else [(n, p, None) for n, p in chosen]
    rows = [None] * len(runs)
    lock = threading.Lock()
    queue = list(enumerate(runs))

    def worker():
        while True:
            with lock:
                if not queue:
                    return
                k, (name, path, size) = queue.pop(0)
            more = ["--tet-size", "%g" % size] if size is not None else []
            rows[k] = one(name, path, a, work, extra + more, "" if size is None else "_%g" % size)
            with lock:
                r = rows[k]
                print("%-16s %-8s %6.1f s  %s" % (name, "" if size is None else "%g" % size, r["seconds"], r["result"]),
                      file=sys.stderr, flush=True)

    threads = [threading.Thread(target=worker) for _ in range(max(1, a.jobs))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    # the options that change results (not where the build or the outputs are)
    shown = ["--timeout %g" % a.timeout] + (["--models " + a.models] if a.models else []) + \
        (["--tet-sizes " + a.tet_sizes] if sizes else [])
    command = "benchmark/corpus.py " + " ".join(shown) + (" -- " + " ".join(extra) if extra else "")
    if sizes:
        by_run = {(name, size): rows[k] for k, (name, _, size) in enumerate(runs)}
        names = [n for n, _ in chosen]
        L = ["## Robustness: every model at several tet sizes", "",
             "- date: %s; command: `%s` (time limit %d s per run, %d at once)" % (
                 datetime.date.today().isoformat(), command, a.timeout, max(1, a.jobs)),
             "- machine: %s; `build/` (-O2, assertions on)" % machine(),
             "- per run: valid, or the cells flipped in parameter space after rounding, or the stage that "
             "stopped it; the other options at their defaults.", ""]
        L += sweep_table(names, sizes, by_run)
        print("\n".join(L))
        if a.results:
            write_results(a.results, L, SWEEP_BEGIN, SWEEP_END)
            print("corpus.py: wrote the robustness section of %s" % a.results, file=sys.stderr)
        if not a.work:
            shutil.rmtree(work)
        return
    L = ["## Corpus: every model at the default options", "",
         "- date: %s; command: `%s` (time limit %d s per model, %d at once)" % (
             datetime.date.today().isoformat(), command, a.timeout, max(1, a.jobs)),
         "- machine: %s; `build/` (-O2, assertions on)" % machine(),
         "- pinned: cells the map's constraints make flat whatever the rounding; flipped: cells with negative "
         "orientation in parameter space (exact predicate), of the continuous map (integers free) and after "
         "rounding; volume (continuous, %): the continuous map's signed parameter volume over the volume the "
         "frames ask for (about 80% where the map only folds locally, near 0 where its constraints collapse it "
         "as a whole); Verdict: VTK's vtkMeshQuality on the written hex mesh; peak MiB: the process's maximum "
         "resident size (VmHWM of hexmesh).", ""]
    L += table(rows)
    print("\n".join(L))
    if a.results:
        write_results(a.results, L)
        print("corpus.py: wrote the corpus section of %s" % a.results, file=sys.stderr)
    if not a.work:
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
