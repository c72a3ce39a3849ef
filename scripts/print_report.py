#!/usr/bin/env python3
"""Prints a hexmesh report (PREFIX.report.json) as a short table."""
import json
import sys

r = json.load(open(sys.argv[1]))


def show(key, value):
    print("  %-28s %s" % (key, "-" if value is None else value))


show("input", r["input"])
show("tets / vertices", "%s / %s" % (r["tets"], r["tet_vertices"]))
for s in r["stages"]:
    show("stage " + s["name"], "%.2f s" % s["seconds"])
for k in ("singularities_before", "singularities_after", "correction", "map"):
    show(k, r[k] and ", ".join("%s %s" % kv for kv in r[k].items()))
show("hexes / vertices", "%s / %s" % (r["hexes"], r["hex_vertices"]))
if r["quality"]:
    for k, v in r["quality"].items():
        show(k, "%.4g" % v if isinstance(v, float) else v)
show("valid", r["valid"])
for e in r["errors"]:
    show("error", e)
for w in r["warnings"]:
    show("warning", w)
