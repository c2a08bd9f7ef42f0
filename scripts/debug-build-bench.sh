#!/usr/bin/env bash
# The kernels in a debug build beside a release build, in one run: criterion's
# `quantity/body_3-2-1/generated` group of `kinematics/benches/kernels.rs`,
# once under the dev profile (opt-level 0, debug assertions on: the sines and
# cosines one value at a time) and once under the bench profile (release),
# then a table of both medians and their ratio.
#
#   scripts/debug-build-bench.sh [FILTER]
#
# FILTER is a criterion filter (default: the generated body 3-2-1 kernels).
set -euo pipefail
cd "$(dirname "$0")/.."
filter=${1:-quantity/body_3-2-1/generated}
for profile in dev bench; do
  cargo bench --profile "$profile" -p kinematics --bench kernels -- \
    --warm-up-time 1 --measurement-time 3 --save-baseline "profile-$profile" "$filter" >/dev/null
done
python3 - "$filter" <<'PY'
import json, pathlib, sys
def medians(profile):
    out = {}
    for f in pathlib.Path("target/criterion").glob(f"**/profile-{profile}/estimates.json"):
        bench = json.loads((f.parent / "benchmark.json").read_text())
        if sys.argv[1] in bench["full_id"]:
            out[bench["full_id"]] = json.loads(f.read_text())["median"]["point_estimate"]
    return out
debug, release = medians("dev"), medians("bench")
print(f"| kernel | debug build | release | ratio |\n| --- | --- | --- | --- |")
for name in sorted(debug):
    d, r = debug[name], release.get(name)
    if r:
        print(f"| {name.rsplit('/', 1)[-1]} | {d:.0f} ns | {r:.1f} ns | {d / r:.1f}× |")
PY
