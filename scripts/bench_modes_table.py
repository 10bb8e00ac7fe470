#!/usr/bin/env python3
"""README's table of the rendering modes from `tubecast bench --json` output:
bench_modes_table.py FILE.json [MORE.json ...] (later files replace earlier rows of the same
scene, mode and step)."""
import json
import sys

rows = {}
for path in sys.argv[1:]:
    for r in json.load(open(path))["results"]:
        if any(m in r["mode"] for m in ("dvr", "cvp", "mida", "peel", "loopback")):  # plain MIP: the main tables
            rows[(r["scene"], r["mode"], r["step_vox"])] = r

scenes = list(dict.fromkeys(k[0] for k in rows))
modes = list(dict.fromkeys(k[1] for k in rows))
steps = sorted({k[2] for k in rows})
print("| scene | path-mode | " + " | ".join(f"ms @ {s:g}" for s in steps) + " | " +
      " | ".join(f"err mean % @ {s:g}" for s in steps) + f" | err p99 % @ {steps[0]:g} |")
print("|---|---|" + "---|" * (2 * len(steps) + 1))
for sc in scenes:
    for m in modes:
        got = [rows.get((sc, m, s)) for s in steps]
        if not any(got):
            continue
        ms = " | ".join(f"{g['median_ms']:.1f}" if g else "" for g in got)
        err = " | ".join(f"{g['err_mean_pct']:.2f}" if g else "" for g in got)
        p99 = f"{got[0]['err_p99_pct']:.1f}" if got[0] else ""
        print(f"| {sc} | {m} | {ms} | {err} | {p99} |")
