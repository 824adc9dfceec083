#!/usr/bin/env bash
# CI: build the scenario-loader fuzzer (tools/fuzz, libFuzzer with ASan and
# UBSan; needs clang) and run it for a bounded time from the seed corpus:
# the examples and tests/corpus. A crash, a sanitizer report, a leak, a
# timeout or an exception other than InputError fails the run; the input
# that caused it is saved as $build/finding-* (add it to tests/corpus/bad/).
# The seed is fixed so that CI explores the same inputs on every run.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${KLEG_FUZZ_BUILD_DIR:-build-fuzz}
seconds=${KLEG_FUZZ_SECONDS:-60}

tools/install-deps.sh clang libclang-rt-14-dev
start=$(date +%s)
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
  -DCMAKE_CXX_COMPILER=clang++ \
  -DKLEG_FUZZ=ON -DKLEG_BUILD_TESTS=OFF > /dev/null
cmake --build "$build" -j2 --target fuzz_scenario
built=$(date +%s)

# New inputs go to a scratch folder; the seed folders are only read.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
"$build/tools/fuzz/fuzz_scenario" "$work" examples tests/corpus tests/corpus/bad \
  -dict=tools/fuzz/scenario.dict -seed=1 -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$build/finding-" -print_final_stats=1
echo "fuzz: build $((built - start)) s, fuzzing ${seconds} s, no findings"
