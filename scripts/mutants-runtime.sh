#!/usr/bin/env bash
# The runtime crate's full mutation run, one group of files at a time, each
# against the tests that exercise it (TESTING.md, "The runtime crate").
#
#   cargo install cargo-mutants --locked --version 27.1.0   # the version of TESTING.md's full runs
#   scripts/mutants-runtime.sh              # every group, in this order
#   scripts/mutants-runtime.sh batch euler  # some of them
#
# `.cargo/mutants-runtime.toml` mutates the same files in one run, but every
# mutant then rebuilds and runs every test binary any of them needs; here a
# mutant of `dynamic_chain.rs` rebuilds only `run_time_chains`. Each group
# writes target/mutants/<group>/mutants.out; run it from a clean clone, on a
# machine doing nothing else (two jobs, each in its own copy of the tree).
# `--iterate` (appended with ITERATE=1) re-tests only what a group's last run
# did not catch, after tests were added.
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_PROFILE_DEV_DEBUG=0 PROPTEST_CASES=16
group() {
  local name=$1
  shift
  echo "$(date +%T) $name"
  mkdir -p target/mutants
  cargo mutants --no-config -p kinematics --jobs 2 --timeout "${TIMEOUT:-180}" --build-timeout 900 \
    ${ITERATE:+--iterate} -o "target/mutants/$name" "$@"
}
run() {
  case $1 in
  chain) group chain -f kinematics/src/dynamic_chain.rs -f kinematics/src/orientation.rs \
    -- -p kinematics-tests --test run_time_chains --test extraction ;;
  batch)
    # On a processor with AVX2 the slice batches take avx2.rs; what that
    # leaves is tested again on the SSE2 lanes, as .ci/run tests both.
    # `chains` runs the chain! batches (batch::matrices).
    local files=(-f kinematics/src/batch.rs -f kinematics/src/batch/avx2.rs)
    group batch "${files[@]}" -- -p kinematics --lib -p kinematics-tests --test batch --test chains
    KINEMATICS_NO_AVX2=1 ITERATE=1 group batch "${files[@]}" \
      -- -p kinematics --lib -p kinematics-tests --test batch --test chains
    ;;
  euler) group euler -f kinematics/src/euler.rs -f kinematics/src/continuous.rs \
    -- -p kinematics --lib -p kinematics-tests --test attitude --test extraction \
    --test continuity --test ranges --test numeric --test batch ;;
  propagate) group propagate -f 'kinematics/src/propagate/*.rs' -f kinematics/src/motion.rs \
    -- -p kinematics --lib -p kinematics-tests --test propagation --test attitude --test numeric ;;
  plumbing) group plumbing -f kinematics/src/rotation_sequence.rs -f kinematics/src/dynamic.rs \
    -f kinematics/src/sequence.rs -f kinematics/src/quaternion.rs -f kinematics/src/error.rs \
    -- -p kinematics --lib -p kinematics-tests --test attitude --test extraction --test ranges \
    --test continuity --test propagation --test batch --test numeric ;;
  sincos)
    # A build with debug assertions evaluates `packed` and `lanes` one angle
    # at a time (sin_cos.rs, "Debug builds"), and x86.rs's AVX blocks compile
    # only for a target with AVX: what the first pass leaves is tested again
    # with debug assertions off (the vector forms, as a release build runs
    # them) and for the machine's own CPU (as .ci/run runs the unit tests).
    local files=(-f kinematics/src/sin_cos.rs -f kinematics/src/sin_cos/scalar.rs
      -f kinematics/src/batch/x86.rs)
    local tests=(-- -p kinematics --lib -p kinematics-tests --test sin_cos --test batch)
    group sincos "${files[@]}" "${tests[@]}"
    # The vector forms at opt-level 0 are slow: the baseline's tests took
    # 292 s of this pass on 2026-12-18, and some mutants' over 6 minutes.
    CARGO_PROFILE_DEV_DEBUG_ASSERTIONS=false ITERATE=1 TIMEOUT=480 group sincos "${files[@]}" "${tests[@]}"
    RUSTFLAGS="${RUSTFLAGS:-} -C target-cpu=native" ITERATE=1 group sincos "${files[@]}" "${tests[@]}"
    ;;
  interpreter) group interpreter -f kinematics/src/interpreter.rs -f kinematics/src/chain.rs \
    -- -p kinematics --lib -p kinematics-tests --test run_time_chains --test chains ;;
  *)
    echo "no group $1; the groups: chain batch euler propagate plumbing sincos interpreter" >&2
    exit 2
    ;;
  esac
}
for g in "${@:-chain batch euler propagate plumbing sincos interpreter}"; do
  for one in $g; do run "$one"; done
done
