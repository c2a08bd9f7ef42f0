#!/usr/bin/env bash
# Pinocchio's C++ timings beside `cargo bench -p kinematics --bench chains`:
# installs the `pin` wheel (with its headers and libraries) and Eigen's
# headers into target/pin-venv, builds bench.cpp at -O3 with the definitions
# Pinocchio's CMake config exports, and runs it. Not part of CI.
set -euo pipefail
cd "$(dirname "$0")/../.."
venv=target/pin-venv
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
"$venv/bin/pip" install -q pin cmeel-eigen
prefix=$(ls -d "$venv"/lib/python3*/site-packages/cmeel.prefix)
g++ -O3 -DNDEBUG -std=c++17 \
  -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 \
  -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12 \
  -DPINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION \
  -I"$prefix/include" -I"$prefix/include/eigen3" \
  bench/pinocchio/bench.cpp -o target/pinocchio-bench \
  -L"$prefix/lib" -Wl,-rpath,"$prefix/lib" -lpinocchio_default
target/pinocchio-bench
