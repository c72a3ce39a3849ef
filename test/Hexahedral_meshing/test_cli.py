#!/usr/bin/env python3
"""Tests of the `hexmesh` command line.

Usage: test_cli.py HEXMESH BAD_INPUT_DIR DATA_DIR [MEMORY_SCALE [MEMORY_EXTRA_MIB]]

- every file of BAD_INPUT_DIR (and a missing file) is refused with exit code 2, a one-line
  message on stderr, and no output file;
- option errors exit with 2, --help with 0;
- a run that stops after a stage exits 0 and writes the tet mesh and a report with every
  documented field; a run asking for a stage that does not exist yet exits 3 and says so
  in the report; a tet mesh written by hexmesh is accepted as input;
- inputs estimated to need more memory than the limit are refused up front (exit 2), and
  the estimate bounds the peak memory of real runs (times MEMORY_SCALE plus MEMORY_EXTRA_MIB:
  4 and 1024 under ASan, 1 and 0 otherwise);
- the self-intersecting elk is refused without --repair (the message names --repair) and
  meshed with it.
"""
import json
import re
import os
import shutil
import subprocess
import sys
import tempfile

REPORT_KEYS = ["input", "tets", "tet_vertices", "stages", "singularities_before", "singularities_after",
               "correction", "map", "hexes", "hex_vertices", "quality", "valid", "errors"]

failures = 0


def check(cond, what):
    global failures
    if not cond:
        failures += 1
        print("FAILED:", what)


def run(hexmesh, args, cwd):
    return subprocess.run([hexmesh] + args, capture_output=True, text=True, cwd=cwd, timeout=600)


def peak_memory_mib(hexmesh, args, cwd):
    """exit code and peak resident memory (MiB) of one hexmesh run"""
    p = subprocess.Popen([hexmesh] + args, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(p.pid, 0)
    p.returncode = os.waitstatus_to_exitcode(status)
    return p.returncode, usage.ru_maxrss / 1024.


def check_bad_inputs(hexmesh, bad_dir, work):
    """bad input: exit 2, one line naming the problem, nothing written"""
    bad_files = sorted(os.listdir(bad_dir))
    bad_files = [f for f in bad_files if f != "README.md"]
    check(len(bad_files) >= 30, "at least 30 bad inputs (found %d)" % len(bad_files))
    cases = [os.path.join(bad_dir, f) for f in bad_files] + [os.path.join(work, "missing.off")]
    for path in cases:
        out_dir = os.path.join(work, "bad_out")
        os.makedirs(out_dir, exist_ok=True)
        r = run(hexmesh, [path, "-o", os.path.join(out_dir, "x"), "--stop-after", "tets", "--quiet"], work)
        lines = [l for l in r.stderr.splitlines() if l.strip()]
        name = os.path.basename(path)
        check(r.returncode == 2, "%s: exit code %d (expected 2); stderr: %s" % (name, r.returncode, r.stderr.strip()))
        check(len(lines) == 1, "%s: expected one line on stderr, got %d" % (name, len(lines)))
        check(len(lines) == 1 and lines[0].startswith("hexmesh: ") and name in lines[0],
              "%s: the message names the file" % name)
        check(os.listdir(out_dir) == [], "%s: files written: %s" % (name, os.listdir(out_dir)))
        print("%-32s exit %d  %s" % (name, r.returncode, lines[0] if lines else ""))
        shutil.rmtree(out_dir)


def check_options(hexmesh, data_dir, work):
    """options"""
    r = run(hexmesh, ["--help"], work)
    check(r.returncode == 0 and "Usage" in r.stdout and "--stop-after" in r.stdout, "--help")
    # the help and the README's synopsis name the same options
    help_options = set(re.findall(r"(?m)^\s+(?:-\w, )?(--[a-z-]+)", r.stdout))
    with open(os.path.join(data_dir, "..", "README.md")) as f:
        readme = f.read()
    synopsis = readme.split("hexmesh [INPUT]", 1)[1].split("```", 1)[0]
    readme_options = set(re.findall(r"--[a-z-]+", synopsis))
    check(len(help_options) >= 12 and help_options == readme_options,
          "--help and README synopsis: only in the help %s, only in the README %s" % (
              sorted(help_options - readme_options), sorted(readme_options - help_options)))
    for args in (["--frobnicate"], ["--tet-size", "abc"], ["--tet-size", "0"], ["--tet-size"],
                 ["--hex-size", "-1"], ["--feature-angle", "400"], ["--feature-angle", "0"], ["--feature-angle", "180"], ["--refine-surface", "-5"], ["--refine-surface", "180"], ["--stop-after", "never"],
                 ["--threads", "0"], ["--max-memory", "0"], ["--max-memory", "x"], ["a.off", "b.off"],
                 ["--resmoothing", "newton"], ["--resmoothing"]):
        r = run(hexmesh, args, work)
        check(r.returncode == 2 and r.stderr.strip(), "options %s: exit %d" % (args, r.returncode))
        check(not os.listdir(work), "options %s wrote files" % args)


def check_stopped_run(hexmesh, work):
    """a run that stops after the tets"""
    prefix = os.path.join(work, "out", "cube")
    r = run(hexmesh, ["shape:cube", "-o", prefix, "--stop-after", "tets", "--tet-size", "0.1"], work)
    check(r.returncode == 0, "shape:cube --stop-after tets: exit %d: %s" % (r.returncode, r.stderr))
    check("tets" in r.stdout and " s " in r.stdout, "a progress line with the stage time")
    check(os.path.exists(prefix + ".tets.mesh"), "tets.mesh written")
    check(not os.path.exists(prefix + ".hex.mesh"), "no hex mesh faked")
    with open(prefix + ".report.json") as f:
        rep = json.load(f)
    for k in REPORT_KEYS:
        check(k in rep, "report key %s" % k)
    check(rep["tets"] and rep["tets"] > 100, "tets counted")
    check(rep["stages"][0]["name"] == "tets" and rep["stages"][0]["seconds"] >= 0, "stage time")
    check(rep["valid"] is False and rep["errors"] == [], "stopped run: no hex mesh, no error")
    check(rep["hexes"] is None and rep["quality"] is None, "null fields for stages not run")
    # the tet mesh is accepted as input and gives the same mesh
    r2 = run(hexmesh, [prefix + ".tets.mesh", "-o", prefix + "_again", "--stop-after", "tets", "--quiet"], work)
    check(r2.returncode == 0, "tet mesh as input: exit %d: %s" % (r2.returncode, r2.stderr))
    with open(prefix + "_again.report.json") as f:
        rep2 = json.load(f)
    check(rep2["tets"] == rep["tets"] and rep2["tet_vertices"] == rep["tet_vertices"], "same tet mesh read back")
    check(rep2["details"]["tet_feature_corners"] == 8, "cube corners found again on the tet boundary")
    # a frame field given with the tet mesh: the cube's own axes are a field aligned with
    # every face, so the map is the identity scaled and the hexes a grid; frames with a
    # surface input, or one frame short, are refused before anything is written
    frames = os.path.join(work, "cube.frames")
    with open(frames, "w") as f:
        f.write("1 0 0 0 1 0 0 0 1\n" * rep["tets"])
    r3 = run(hexmesh, [prefix + ".tets.mesh", "--frames", frames, "-o", prefix + "_frames", "--hex-size", "0.1",
                       "--quiet"], work)
    check(r3.returncode == 0, "--frames: exit %d: %s" % (r3.returncode, r3.stderr))
    with open(prefix + "_frames.report.json") as f:
        rep3 = json.load(f)
    check(rep3["valid"] and rep3["warnings"] == ["frame field read from " + frames],
          "--frames: valid hexes, the frames named (%s)" % rep3["warnings"])
    sb3 = rep3["singularities_before"]
    check(sb3["compound"] == 0 and sb3["zigzag_inner"] + sb3["zigzag_surface"] == 0 and sb3["fold"] == 0,
          "--frames: the identity field needs no correction")
    # the unit cube at a hex edge of 0.1 x its diagonal: 1 / 0.173 = 5.8, six hexes a side
    check(rep3["hexes"] == 6 ** 3, "--frames: a 6 x 6 x 6 grid (%s hexes)" % rep3["hexes"])
    for args in (["shape:cube", "--frames", frames], [prefix + ".tets.mesh", "--frames", frames + ".short"]):
        with open(frames + ".short", "w") as f:
            f.write("1 0 0 0 1 0 0 0 1\n" * (rep["tets"] - 1))
        before = set(os.listdir(work))
        r4 = run(hexmesh, args + ["-o", os.path.join(work, "refused")], work)
        check(r4.returncode == 2 and "frame" in r4.stderr, "%s: exit %d: %s" % (args, r4.returncode, r4.stderr))
        check(set(os.listdir(work)) == before, "%s: nothing written" % args)
    return prefix


def check_correction_runs(hexmesh, data_dir, work):
    """--stop-after correction: before and after in the graph file, counts in the report"""
    for model in ("shape:cube", "shape:cylinder", os.path.join(data_dir, "sphere.off"), os.path.join(data_dir, "fandisk.off")):
        out = os.path.join(work, "corr_" + os.path.basename(model).replace(":", "_"))
        r = run(hexmesh, [model, "-o", out, "--stop-after", "correction", "--quiet"], work)
        check(r.returncode == 0, "%s --stop-after correction: exit %d: %s" % (model, r.returncode, r.stderr))
        with open(out + ".report.json") as f:
            rep = json.load(f)
        sa = rep["singularities_after"]
        check(sa is not None and sa["compound"] == 0 and sa["zigzag_inner"] + sa["zigzag_surface"] == 0,
              "%s: corrected" % model)
        # a split consumes a compound edge, and a zigzag removal creates at most one
        c, sb = rep["correction"], rep["singularities_before"]
        check(c is not None and c["compound_splits"] <= sb["compound"] + c["zigzag_removals"],
              "%s: correction counts" % model)
        with open(out + ".singularities.vtk") as f:
            vtk = f.read()
        stage = vtk.split("SCALARS stage int 1\nLOOKUP_TABLE default\n")[1].split()
        check("0" in stage and "1" in stage, "%s: the graph file has the graph before and after" % model)


def check_gauss_newton(hexmesh, work):
    """the paper's re-smoothing (--resmoothing gauss-newton): it ran, lowered the energy, and its
    map is the same with two threads (its sums are added in a fixed order)"""
    maps = []
    for tag, extra in (("t1", []), ("t2", ["--threads", "2"])):
        out = os.path.join(work, "gn_" + tag)
        r = run(hexmesh, ["shape:cylinder", "-o", out, "--resmoothing", "gauss-newton", "--stop-after", "map",
                          "--quiet"] + extra, work)
        check(r.returncode == 0, "cylinder --resmoothing gauss-newton: exit %d: %s" % (r.returncode, r.stderr))
        with open(out + ".report.json") as f:
            rep = json.load(f)
        d = rep["details"]
        check(d["resmoothing_gauss_newton_steps"] > 0, "gauss-newton: penalty steps taken")
        check(d["resmoothing_energy_after"] < d["resmoothing_energy_before"], "gauss-newton: energy lowered")
        check(rep["map"] is not None and rep["map"]["flipped_cells"] == 0, "gauss-newton: cylinder map without flips")
        with open(out + ".map.vtk", "rb") as f:
            maps.append(f.read())
    check(maps[0] == maps[1], "gauss-newton: the same map with 1 and 2 threads")


def check_map_runs(hexmesh, work):
    """--stop-after map: the parametrized tets for viewing, map figures in the report"""
    for model, ok in (("shape:cube", True), ("shape:box-with-hole", True)):
        out = os.path.join(work, "map_" + model.replace(":", "_"))
        r = run(hexmesh, [model, "-o", out, "--stop-after", "map", "--hex-size", "0.1", "--quiet"], work)
        check(r.returncode == 0, "%s --stop-after map: exit %d: %s" % (model, r.returncode, r.stderr))
        with open(out + ".report.json") as f:
            rep = json.load(f)
        mp = rep["map"]
        check(mp is not None and mp["flipped_cells"] == 0 and mp["integer_variables"] > 0, "%s: map counts" % model)
        check(rep["stages"][-1]["name"] == "map", "%s: last stage is map" % model)
        with open(out + ".map.vtk") as f:
            vtk = f.read()
        ncells = int(vtk.split("CELL_TYPES ")[1].split()[0])
        check(ncells == rep["tets"] and "VECTORS uvw double" in vtk, "%s: map.vtk has every tet and uvw" % model)
        orient = vtk.split("SCALARS orientation int 1\nLOOKUP_TABLE default\n")[1].split("SCALARS")[0].split()
        check(len(orient) == ncells and "-1" not in orient, "%s: no flipped cell in map.vtk" % model)


def check_full_cube(hexmesh, work, prefix):
    """the full pipeline on the cube: a valid hex mesh, written in both formats"""
    r = run(hexmesh, ["shape:cube", "-o", prefix + "_full", "--tet-size", "0.1", "--hex-size", "0.1", "--quiet"], work)
    check(r.returncode == 0, "full pipeline on the cube: exit %d: %s" % (r.returncode, r.stderr))
    with open(prefix + "_full.report.json") as f:
        rep = json.load(f)
    k = round(1 / (0.1 * 3 ** 0.5))  # hexes per side: the faces sit at integers 1/h apart
    check(rep["valid"] is True and rep["hexes"] == k ** 3 and not rep["errors"], "cube: valid, %d hexes" % k ** 3)
    check(abs(rep["quality"]["sj_min"] - 1) < 1e-9, "cube: every scaled Jacobian is 1")
    check(os.path.exists(prefix + "_full.hex.mesh") and os.path.exists(prefix + "_full.hex.vtk"), "hex files written")
    with open(prefix + "_full.hex.vtk") as f:
        vtk = f.read()
    check(int(vtk.split("CELLS ")[1].split()[0]) == k ** 3, "hex.vtk has every hex")


def check_determinism(hexmesh, work):
    """determinism: the same input twice, and with --threads 2, gives byte-identical files"""
    outs = []
    for tag, extra in (("a", []), ("b", []), ("t2", ["--threads", "2"])):
        pre = os.path.join(work, "det_" + tag)
        r = run(hexmesh, ["shape:box-with-hole", "-o", pre, "--quiet"] + extra, work)
        check(r.returncode == 0, "determinism run %s: exit %d: %s" % (tag, r.returncode, r.stderr))
        outs.append(pre)
    for ext in (".tets.mesh", ".singularities.vtk", ".hex.mesh", ".hex.vtk"):
        blobs = []
        for pre in outs:
            with open(pre + ext, "rb") as f:
                blobs.append(f.read())
        check(len(blobs[0]) > 0 and blobs[0] == blobs[1] == blobs[2], "byte-identical %s across runs and threads" % ext)


def check_limits(hexmesh, data_dir, work, prefix, memory_scale, memory_extra):
    """limits: what cannot fit is refused before meshing (a run that started would not end: a
    billion tets), with exit 2, the estimate in the message, and nothing written"""
    out_dir = os.path.join(work, "limit_out")
    os.makedirs(out_dir)
    for args, what in ((["shape:cube", "--tet-size", "0.0005"], "a billion tets"),
                       (["shape:cube", "--max-memory", "20"], "a 20 MiB limit"),
                       ([prefix + ".tets.mesh", "--max-memory", "1"], "a tet mesh over a 1 MiB limit")):
        r = run(hexmesh, args + ["-o", os.path.join(out_dir, "x"), "--quiet"], work)
        check(r.returncode == 2 and "MiB of memory" in r.stderr and "--max-memory" in r.stderr,
              "%s refused up front: exit %d: %s" % (what, r.returncode, r.stderr.strip()))
        check(os.listdir(out_dir) == [], "%s: files written: %s" % (what, os.listdir(out_dir)))
    # the estimate bounds what a run really uses
    for model in ("shape:cylinder", os.path.join(data_dir, "fandisk.off")):
        pre = os.path.join(work, "mem_" + os.path.basename(model).replace(":", "_"))
        code, peak = peak_memory_mib(hexmesh, [model, "-o", pre, "--stop-after", "map", "--quiet"], work)
        with open(pre + ".report.json") as f:
            rep = json.load(f)
        est = rep["details"]["estimated_memory_mb"]
        print("%s: peak %.0f MiB, estimated %.0f MiB" % (model, peak, est))
        check(rep["map"] is not None and peak <= memory_scale * est + memory_extra, "%s: peak %.0f MiB within the estimate %.0f MiB" % (model, peak, est))
        if rep["map"] is not None and rep["map"]["flipped_cells"] > 0:
            # a failed map's message follows the cause: singular lines pinning cells (named,
            # and no repair spent on them), a continuous map that already folds (the field
            # is not meshable there), or sizes to try
            d = rep["details"]
            lines = d["map_pinning_lines"]
            folds = lines == 0 and d["map_flipped_cells_untangled"] > 0
            err = rep["errors"][0]
            check(code == 3 and ("reach the surface" in err) == (lines > 0) and
                  ("continuous map" in err) == folds and
                  ("try a smaller" in err) == (lines == 0 and not folds) and
                  ("pinned flat" in err) == (d["map_pinned_cells"] > 0),
                  "%s: failed map's error fits its %d pinning lines: %s" % (model, lines, err))
            if lines > 0:
                check(d["map_untangling_iterations"] == 0 and d["map_stiffening_rounds"] == 0,
                      "%s: lines pin cells: repairs skipped: %s" % (model, rep["errors"][0]))


def check_dirty_input(hexmesh, data_dir, work):
    """dirty input: elk refused, then repaired"""
    elk = os.path.join(data_dir, "elk.off")
    r = run(hexmesh, [elk, "-o", os.path.join(work, "elk"), "--stop-after", "tets", "--quiet"], work)
    check(r.returncode == 2 and "--repair" in r.stderr, "elk without --repair: exit %d: %s" % (r.returncode, r.stderr))
    check(not os.path.exists(os.path.join(work, "elk.report.json")), "nothing written for refused input")
    r = run(hexmesh, [elk, "--repair", "-o", os.path.join(work, "elk"), "--stop-after", "tets", "--quiet"], work)
    check(r.returncode == 0, "elk --repair: exit %d: %s" % (r.returncode, r.stderr))
    with open(os.path.join(work, "elk.report.json")) as f:
        rep = json.load(f)
    check(rep["tets"] > 1000 and any("repair" in w for w in rep["warnings"]), "elk repaired and meshed")
    check(rep["details"]["surface_euler_characteristic"] == 0, "elk keeps its handle (genus 1)")


def check_singularity_runs(hexmesh, data_dir, work):
    """--stop-after singularities on every model: graph file and counts"""
    for model in ("fandisk", "sphere", "elk"):
        out = os.path.join(work, "sing_" + model)
        args = [os.path.join(data_dir, model + ".off"), "-o", out, "--stop-after", "singularities", "--quiet"]
        if model == "elk":
            args.append("--repair")
        r = run(hexmesh, args, work)
        check(r.returncode == 0, "%s --stop-after singularities: exit %d: %s" % (model, r.returncode, r.stderr))
        with open(out + ".report.json") as f:
            rep = json.load(f)
        sb = rep["singularities_before"]
        check(sb is not None and sb["singular_edges"] > 0, "%s: singularities counted" % model)
        check([s["name"] for s in rep["stages"]] == ["tets", "field", "singularities"], "%s: stages" % model)
        with open(out + ".singularities.vtk") as f:
            vtk = f.read()
        ncells = int(vtk.split("CELL_TYPES ")[1].split()[0])
        check(ncells == sb["singular_edges"] + rep["details"]["singular_boundary_vertices"],
              "%s: one VTK cell per singular edge and singular boundary vertex" % model)
        for name in ("class", "valence", "surface", "zigzag", "stage"):
            check("SCALARS %s int 1" % name in vtk, "%s: cell data %s" % (model, name))
        check(rep["details"]["boundary_defect_quarter_turns"] == 4 * rep["details"]["surface_euler_characteristic"],
              "%s: Gauss-Bonnet in the report" % model)
        # crease ends (not hex-meshable) are counted, and named in the progress line; the
        # sphere has no crease at all
        ends = rep["details"]["crease_ends"]
        if model == "sphere":
            check(ends == 0, "sphere: %d crease ends" % ends)
        if ends > 0:
            r = run(hexmesh, [a for a in args if a != "--quiet"], work)
            check(r.returncode == 0 and ("%d crease ends" % ends) in r.stdout + r.stderr,
                  "%s: crease ends in the progress line: %s" % (model, (r.stdout + r.stderr).strip()[-300:]))
        # those the correction leaves are placed, so that a user sees where the field fails
        if model == "fandisk":
            args_c = [a for a in args if a not in ("--quiet", "singularities")] + ["correction"]
            r = run(hexmesh, args_c, work)
            with open(out + ".report.json") as f:
                left = json.load(f)["details"]["crease_ends_after_correction"]
            check(r.returncode == 0 and (left == 0 or ("%d crease ends at (" % left) in r.stdout + r.stderr),
                  "fandisk: the crease ends after the correction, with positions: %s" % (r.stdout + r.stderr).strip()[-300:])


def main():
    hexmesh, bad_dir, data_dir = (os.path.abspath(a) for a in sys.argv[1:4])
    memory_scale = float(sys.argv[4]) if len(sys.argv) > 4 else 1.0
    memory_extra = float(sys.argv[5]) if len(sys.argv) > 5 else 0.0
    work = tempfile.mkdtemp(prefix="hexmesh_cli_")
    try:
        check_bad_inputs(hexmesh, bad_dir, work)
        check_options(hexmesh, data_dir, work)
        prefix = check_stopped_run(hexmesh, work)
        check_correction_runs(hexmesh, data_dir, work)
        check_gauss_newton(hexmesh, work)
        check_map_runs(hexmesh, work)
        check_full_cube(hexmesh, work, prefix)
        check_determinism(hexmesh, work)
        check_limits(hexmesh, data_dir, work, prefix, memory_scale, memory_extra)
        check_dirty_input(hexmesh, data_dir, work)
        check_singularity_runs(hexmesh, data_dir, work)
    finally:
        shutil.rmtree(work)
    print("command line: %d failures" % failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
