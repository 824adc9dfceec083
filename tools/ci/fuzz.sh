#!/usr/bin/env bash
# CI: build the fuzzers (tools/fuzz, libFuzzer with ASan and UBSan; needs
# clang) and run each for a bounded time, about a minute in all:
# fuzz_scenario two thirds of it from the examples and tests/corpus,
# fuzz_inputs (heightmaps and --set items) the rest from the CSV and PGM
# files found there and tools/fuzz/seeds. A crash, a sanitizer report, a
# leak, a timeout or an exception other than InputError fails the run; the
# input that caused it is saved as $build/finding-* or $build/finding-inputs-*
# (add it to tests/corpus/bad/). The seed is fixed so that CI explores the
# same inputs on every run. -O1, as libFuzzer's documentation builds its
# targets: it compiles faster than -O2 and runs little slower instrumented.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${KLEG_FUZZ_BUILD_DIR:-build-fuzz}
seconds=${KLEG_FUZZ_SECONDS:-20}
scenario_seconds=$((seconds * 2 / 3))
inputs_seconds=$((seconds - scenario_seconds))

tools/install-deps.sh clang libclang-rt-14-dev
start=$(date +%s)
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCMAKE_CXX_COMPILER=clang++ \
  -DKLEG_FUZZ=ON -DKLEG_BUILD_TESTS=OFF -DKLEG_CCACHE=OFF -DKLEG_WITH_PINOCCHIO=OFF -DKLEG_WITH_MUJOCO=OFF > /dev/null  # no other tree shares its objects
cmake --build "$build" -j2 --target fuzz_scenario fuzz_inputs
built=$(date +%s)

# New inputs go to scratch folders; the seed folders are only read.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/scenario" "$work/inputs" "$work/seeds"
# fuzz_inputs reads a mode byte first: '0' CSV, '1' PGM (see fuzz_inputs.cpp).
for file in examples/*.csv tests/corpus/bad/*.csv; do { printf 0; cat "$file"; } > "$work/seeds/$(basename "$file")"; done
for file in tests/corpus/bad/*.pgm; do { printf 1; cat "$file"; } > "$work/seeds/$(basename "$file")"; done

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
options=(-seed=1 -max_len=4096 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1)
"$build/tools/fuzz/fuzz_scenario" "$work/scenario" examples tests/corpus tests/corpus/bad \
  -dict=tools/fuzz/scenario.dict -max_total_time="$scenario_seconds" -artifact_prefix="$build/finding-" "${options[@]}"
"$build/tools/fuzz/fuzz_inputs" "$work/inputs" "$work/seeds" tools/fuzz/seeds \
  -dict=tools/fuzz/inputs.dict -max_total_time="$inputs_seconds" -artifact_prefix="$build/finding-inputs-" "${options[@]}"
echo "fuzz: build $((built - start)) s, fuzzing ${scenario_seconds} s + ${inputs_seconds} s, no findings"
