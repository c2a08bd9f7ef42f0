#!/usr/bin/env python3
"""Prints the ratio table of the last `cargo bench -p kinematics --bench kernels` run.

Each generated kernel is divided by its sin_cos floor and by the other
implementations of the same quantity in the same group; below 1 is faster.
Reads criterion's estimates (median) from target/criterion.
"""
import json
import pathlib
import sys

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "target/criterion")
times = {}
for est in root.glob("**/new/estimates.json"):
    parts = est.relative_to(root).parts[:-2]
    group, bench, case = "/".join(parts[:-2]), parts[-2], parts[-1]
    times[(group, case, bench)] = json.loads(est.read_text())["median"]["point_estimate"]

rows = {}
for (group, case, bench), ns in times.items():
    rows.setdefault((group, case), {})[bench] = ns
if not rows:
    sys.exit(f"no criterion results under {root}: run `cargo bench -p kinematics --bench kernels` first")
print(f"{'group':<24} {'case':<14} {'generated ns':>12}  ratios (generated / other)")
for (group, case), benches in sorted(rows.items()):
    ours = benches.get("generated")
    if ours is None:
        continue
    others = ", ".join(f"{name} {ours / ns:.2f}" for name, ns in sorted(benches.items()) if name != "generated")
    print(f"{group:<24} {case:<14} {ours:12.1f}  {others}")
