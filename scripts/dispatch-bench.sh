#!/usr/bin/env bash
# The slice batches on the four builds a user meets, in one run, then one
# table: criterion's body 3-2-1 `base_to_body` and `rates_from_omega_body`
# rows of `kinematics/benches/batch.rs` (the batch, its `_columns` form and a
# loop of single calls, 2^20 elements, f64 and f32)
#
# - default: the default x86-64 target, the batches taking their run-time
#   AVX2 entry points (kinematics/src/batch/avx2.rs) where the processor has
#   AVX2;
# - sse2: the same binary with KINEMATICS_NO_AVX2=1, the SSE2 lanes the
#   default target compiles;
# - native: RUSTFLAGS="-C target-cpu=native" (AVX2 and FMA here);
# - debug+tip: a debug build with the guide's tip, every dependency (the
#   kinematics crate among them) at opt-level 2 and the calling crate at 0,
#   KINEMATICS_DEBUG_LANES=0 as in a user's crate (this repository's
#   .cargo/config.toml sets it to 1 for its tests).
#
#   scripts/dispatch-bench.sh
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD/target/criterion"
filter='body 3-2-1( rates_from_omega_body)?$'
only='(generated|columns|scalar_loop)/'
args=(--warm-up-time 1 --measurement-time 3)
bench() {
  local name=$1
  shift
  "$@" -p kinematics --bench batch -- "${args[@]}" --save-baseline "$name" "$only.*$filter" \
    >/dev/null
}
# Three rounds, each build once a round, and the least median of the three:
# this machine's speed drifts by up to 2x over minutes, more than the
# differences measured.
rounds=${ROUNDS:-3}
for round in $(seq "$rounds"); do
  bench "default-$round" cargo bench
  KINEMATICS_NO_AVX2=1 bench "sse2-$round" cargo bench
  RUSTFLAGS="-C target-cpu=native" CARGO_TARGET_DIR=target/native CRITERION_HOME="$root" \
    bench "native-$round" cargo bench
  KINEMATICS_DEBUG_LANES=0 bench "debug-tip-$round" cargo bench --profile dev \
    --config 'profile.dev.package."*".opt-level = 2' \
    --config 'profile.dev.package.kinematics.opt-level = 2'
done
python3 - "$root" <<'PY'
import json, pathlib, sys
root = pathlib.Path(sys.argv[1])
runs = ["default", "sse2", "native", "debug-tip"]
rows = {}
for run in runs:
    for f in root.glob(f"batch f*/**/{run}-*/estimates.json"):
        if not f.parent.name.removeprefix(run + "-").isdigit():
            continue
        bench = json.loads((f.parent / "benchmark.json").read_text())
        ms = json.loads(f.read_text())["median"]["point_estimate"] / 1e6
        form = rows.setdefault((bench["group_id"], bench["value_str"]), {}).setdefault(bench["function_id"], {})
        form[run] = min(form.get(run, ms), ms)
print("| group | quantity | form | default | default, SSE2 lanes | native | debug + tip | default / native |")
print("| --- | --- | --- | --- | --- | --- | --- | --- |")
for (group, case), forms in sorted(rows.items()):
    for form in ["generated", "columns", "scalar_loop"]:
        t = forms.get(form)
        if not t:
            continue
        cells = " | ".join(f"{t[r]:.1f} ms" if r in t else "–" for r in runs)
        ratio = f"{t['default'] / t['native']:.2f}" if "default" in t and "native" in t else "–"
        label = {"generated": "batch", "columns": "columns", "scalar_loop": "loop"}[form]
        print(f"| {group} | {case.removeprefix('body 3-2-1').strip() or 'base_to_body'} | {label} | {cells} | {ratio} |")
print()
for (group, case), forms in sorted(rows.items()):
    b, c, l = (forms.get(k, {}) for k in ["generated", "columns", "scalar_loop"])
    name = f"{group}, {case}"
    if "default" in b and "default" in l:
        print(f"{name}: batch / loop, default {b['default'] / l['default']:.2f}", end="")
        if "debug-tip" in b and "debug-tip" in l:
            print(f", debug + tip {b['debug-tip'] / l['debug-tip']:.2f}", end="")
        if "default" in c:
            print(f"; columns / batch, default {c['default'] / b['default']:.2f}", end="")
        print()
PY
