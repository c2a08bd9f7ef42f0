#!/usr/bin/env python3
"""Prints the ratio table of the last `cargo bench -p kinematics` runs
(`--bench kernels` and `--bench batch`).

Each generated kernel (and each batch entry point) is divided by the other
implementations of the same quantity in the same group, its sin_cos floor
and, for batches, the lanes form and the memory floor; below 1 is faster.
Reads criterion's estimates (median) from target/criterion (or the
directory given). With `--markdown` it prints the table the README shows,
headed by the machine and the date. With `--twice` it reads the two runs
saved as criterion baselines `run1` and `run2` (`cargo bench … --
--save-baseline run1`, then `run2`) and prints every time and ratio as
"run 1 / run 2", so two runs make one table.
"""
import datetime
import json
import os
import pathlib
import platform
import subprocess
import sys

args = [a for a in sys.argv[1:] if not a.startswith("--")]
markdown = "--markdown" in sys.argv
twice = "--twice" in sys.argv
root = pathlib.Path(args[0] if args else "target/criterion")
runs = ["run1", "run2"] if twice else ["new"]


def read(run):
    rows = {}
    for est in root.glob(f"**/{run}/estimates.json"):
        parts = est.relative_to(root).parts[:-2]
        group, bench, case = "/".join(parts[:-2]), parts[-2], parts[-1]
        ns = json.loads(est.read_text())["median"]["point_estimate"]
        rows.setdefault((group, case), {})[bench] = ns
    return rows


per_run = [read(run) for run in runs]
rows = per_run[-1]
if not rows:
    sys.exit(f"no criterion results under {root}: run `cargo bench -p kinematics --bench kernels` first")


def machine():
    model = platform.processor() or platform.machine()
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        rustc = subprocess.run(["rustc", "--version"], capture_output=True, text=True).stdout.strip()
    except OSError:
        rustc = "rustc ?"
    return f"{model}, {os.cpu_count()} cores, {rustc}, {datetime.date.today().isoformat()}"


def fmt(ns):
    return f"{ns / 1e6:.2f} ms" if ns >= 1e5 else f"{ns:.1f} ns"


def ratio(run, key, name):
    benches = run.get(key, {})
    if "generated" not in benches or name not in benches:
        return "?"
    return f"{benches['generated'] / benches[name]:.2f}"


table = []
for key, benches in sorted(rows.items()):
    if "generated" not in benches:
        continue
    group, case = key
    ours = " / ".join(fmt(run[key]["generated"]) if "generated" in run.get(key, {}) else "?" for run in per_run)
    others = ", ".join(
        f"{name} {' / '.join(ratio(run, key, name) for run in per_run)}"
        for name in sorted(benches)
        if name != "generated"
    )
    table.append((group, case, ours, others))

if markdown:
    runs_note = " (run 1 / run 2)" if twice else ""
    print(f"Measured on {machine()}; medians of criterion; the ratios are generated / other{runs_note}.\n")
    print("| group | case | generated | ratio to each other form |")
    print("| --- | --- | --- | --- |")
    for group, case, ours, others in table:
        print(f"| {group} | {case} | {ours} | {others} |")
else:
    print(f"{'group':<24} {'case':<34} {'generated':>10}  ratios (generated / other)")
    for group, case, ours, others in table:
        print(f"{group:<24} {case:<34} {ours:>10}  {others}")
