#!/usr/bin/env bash
# The engine's and the spec language's full mutation run, in groups, each
# against the tests that exercise it (TESTING.md, "Mutation testing").
#
#   cargo install cargo-mutants --locked --version 27.1.0   # the version of TESTING.md's full runs
#   scripts/mutants-engine.sh                # every group, in this order
#   scripts/mutants-engine.sh chains         # some of them
#   LIST=1 scripts/mutants-engine.sh         # only list each group's mutants
#   SHARD=0/4 scripts/mutants-engine.sh sequences  # a quarter of a group
#
# `.cargo/mutants.toml` runs the engine's own tests, which is all the
# rotation-sequence code needs. The chain code's tests are mostly in
# `tests/` (the numeric composition, the snapshots, `chain!` and the
# run-time `Chain`), so its mutants need the tests crate, whose rebuild a
# mutant of the sequence engine would turn into a rebuild of the whole
# runtime: hence the groups. `chains` is every file of the chain engine and
# its printers; `sequences` the rest of both crates, on the engine's tests;
# `spec-chain` the chain language, on the spec crate's and the engine's
# tests (the chain grammar is read by the engine's CLI and tables; a mutant
# of the spec crate rebuilds everything above it, so the tests crate is left
# out there). Each group writes target/mutants/<group>/mutants.out; run it
# from a clean clone, on a machine doing nothing else. `--iterate` (with
# ITERATE=1) re-tests only what a group's last run did not catch. `sequences`
# takes about 2.5 to 3 hours (38–59 minutes a quarter): SHARD=k/n runs its
# k-th of n parts into target/mutants/sequences-k-of-n, so that it can be
# run over several sittings and the parts' counts added (at one commit: the
# parts divide the list of mutants, which any change to the mutated files
# shifts). `chains` takes about 3 hours too. To finish a group after a part
# was stopped, move the part's directory to target/mutants/<group> and run
# ITERATE=1 without SHARD, which tests all the part did not catch, the other
# parts included: cargo-mutants shards the list left after `--iterate`'s
# skipping, not the whole list, so ITERATE=1 SHARD=k/n is not part k again.
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_PROFILE_DEV_DEBUG=0 PROPTEST_CASES=16
chain_files=(-f 'kinematics-gen/src/chain/*.rs' -f kinematics-gen/src/emit/chain_table.rs
  -f kinematics-gen/src/emit/chain_code.rs -f kinematics-gen/src/emit/rust/chain.rs)
group() {
  local name=$1
  shift
  echo "$(date +%T) $name"
  mkdir -p target/mutants
  cargo mutants --no-config --jobs 2 --timeout 120 --build-timeout 900 \
    ${ITERATE:+--iterate} ${LIST:+--list} ${SHARD:+--shard "$SHARD"} \
    -o "target/mutants/$name${SHARD:+-${SHARD/\//-of-}}" "$@"
}
run() {
  case $1 in
  chains) group chains -p kinematics-gen "${chain_files[@]}" \
    -- --lib --test cli --test formats --test robustness -p kinematics-tests \
    --test chain_engine --test chain_formats --test chain_tables --test chains --test run_time_chains ;;
  sequences) group sequences -p kinematics-gen -p kinematics-spec \
    -e 'kinematics-gen/src/chain/*.rs' -e kinematics-gen/src/emit/chain_table.rs \
    -e kinematics-gen/src/emit/chain_code.rs -e kinematics-gen/src/emit/rust/chain.rs \
    -e kinematics-gen/src/emit/figure.rs -e kinematics-gen/src/main.rs \
    -e 'kinematics-spec/src/chain/*.rs' -- --lib --tests -p kinematics-gen ;;
  spec-chain) group spec-chain -p kinematics-spec -f 'kinematics-spec/src/chain/*.rs' \
    -- --lib --tests -p kinematics-gen ;;
  *)
    echo "no group $1; the groups: chains sequences spec-chain" >&2
    exit 2
    ;;
  esac
}
for g in "${@:-chains sequences spec-chain}"; do
  for one in $g; do run "$one"; done
done
