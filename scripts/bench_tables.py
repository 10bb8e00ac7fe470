#!/usr/bin/env python3
"""Markdown tables for README from `tubecast bench --json` output: bench_tables.py FILE.json"""
import json
import sys

rows = json.load(open(sys.argv[1]))["results"]


def pick(**kw):
    return [r for r in rows if all(r[k] == v for k, v in kw.items())]


def table(items, cols):
    head = "| " + " | ".join(c[0] for c in cols) + " |"
    sep = "|" + "|".join("---" for _ in cols) + "|"
    body = ["| " + " | ".join(c[1](r) for c in cols) + " |" for r in items]
    return "\n".join([head, sep] + body)


f1 = lambda k: (lambda r: f"{r[k]:.1f}")
f2 = lambda k: (lambda r: f"{r[k]:.2f}")
f3 = lambda k: (lambda r: f"{r[k]:.3f}")
scene = ("scene", lambda r: r["scene"])
mode = ("path", lambda r: r["mode"])
common = [("tests/covered px", lambda r: f"{r.get('tests_per_covered_px', 0):.1f}"), ("ms/frame (p10-p90)", lambda r: f"{r['median_ms']:.1f} ({r['p10_ms']:.1f}-{r['p90_ms']:.1f})"),
          ("project ms", f1("project_ms")), ("cast ms", f1("cast_ms")),
          ("rays", lambda r: f"{r['rays'] / 1000:.1f} k"), ("samples", lambda r: f"{r['samples'] / 1e6:.2f} M"),
          ("err mean %", f3("err_mean_pct")), ("err p99 %", f2("err_p99_pct")), ("err max %", f2("err_max_pct")),
          ("cover %", f3("coverage_mismatch_pct")), ("names %", f3("name_mismatch_pct")), ("depth mm", f2("depth_err_mm"))]
maxthreads = max(r["threads"] for r in rows)
base = dict(width=500, step_vox=0.5, margin=1.0, threads=maxthreads)
order = {"selective": 0, "selective-default-view": 1, "block-vessels": 2, "block-volume": 3}
rows = [r for r in rows if r["mode"] in order]  # the rendering modes have their own script
scenes = list(dict.fromkeys(r["scene"] for r in rows))
key = lambda r: (scenes.index(r["scene"]), order[r["mode"]], r["width"] * r["height"], r["step_vox"], r["margin"], r["threads"])

out = {}
out["DEFAULTS"] = table(sorted(pick(**base) + pick(width=500, step_vox=0.5, margin=1.0, threads=1), key=key),
                        [scene, mode, ("threads", lambda r: str(r["threads"]))] + common + [("peak RSS MB", f1("peak_rss_mb"))])
out["STEPS"] = table(sorted([r for r in rows if r["width"] == 500 and r["margin"] == 1.0 and r["threads"] == maxthreads], key=key),
                     [scene, mode, ("step", lambda r: f"{r['step_vox']:g}")] + common)
out["MARGINS"] = table(sorted(pick(mode="selective", width=500, step_vox=0.5, threads=maxthreads), key=key),
                       [scene, ("margin", lambda r: f"{r['margin']:g}")] + common)
out["SIZES"] = table(sorted(pick(step_vox=0.5, margin=1.0, threads=maxthreads), key=key),
                     [scene, mode, ("size", lambda r: f"{r['width']}" if r["width"] == r["height"] else f"{r['width']}x{r['height']}")] + common)
for k, v in out.items():
    print(f"<!-- {k} -->\n{v}\n")
