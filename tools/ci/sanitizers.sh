#!/usr/bin/env bash
# CI: build everything with AddressSanitizer and UndefinedBehaviorSanitizer
# (KLEG_SANITIZE) in a second build folder and run the test suite there, all
# but the tests of the Python and JavaScript code (label `script`).
# Any report fails the run: ASan aborts, UBSan halts, LeakSanitizer checks
# every process at exit. Debug information is line tables only (-g1): enough
# for the file:line of every frame in a report, and a faster build. -O1, as
# AddressSanitizer's documentation advises: it compiles in about half the
# time of -O2 here and the instrumented tests run little slower. Neither the
# Python module (its tests, label `script`, are not run here) nor ccache (no
# other tree compiles with these flags: every object would be a miss, each
# paying for the cache's own preprocessing) is part of this build, nor the
# robot layer (Pinocchio, a prebuilt library without the sanitizers): its
# Pinocchio translation units would double this build's time. The suite then
# runs as a build without Pinocchio does, robot.urdf refused with one line.
# The tests' own code and the commands' compile at -O0 (tests/CMakeLists.txt,
# tools/kleg/CMakeLists.txt). The programs are linked as position-dependent
# executables (-no-pie): an instrumented PIE has three million relocations
# to apply before main. Each test program runs as 8 shards, each one process
# (KLEG_TEST_SHARDS): a process takes a quarter of a second to start here.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${KLEG_ASAN_BUILD_DIR:-build-asan}

start=$(date +%s)
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DKLEG_SANITIZE=ON -DCMAKE_EXE_LINKER_FLAGS=-no-pie -DKLEG_TEST_SHARDS=8 \
  -DKLEG_BUILD_BENCH=OFF -DKLEG_PYTHON=OFF -DKLEG_CCACHE=OFF -DKLEG_WITH_PINOCCHIO=OFF -DKLEG_WITH_MUJOCO=OFF > /dev/null
cmake --build "$build" -j2
built=$(date +%s)

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:check_initialization_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# The tests that solve every example again, those that run kleg plan on
# each common mistake, the gap at eleven places and the stepping-stone plans
# are the Release suite's: under the sanitizers they take minutes, and the
# blocks, solvers, timing search and diagnosis they run are run on the
# smaller problems of the other tests.
# Modules.*: under the sanitizers kleg links the libraries it opens when
# first used elsewhere (tools/kleg/CMakeLists.txt), which those tests check.
export GTEST_FILTER='-Modules.*:IpmSolver.ReachesIpoptsOptimumOnEveryExample:ModelLadder.ThePointMassOptimumIsNeverAboveTheCentroidalOneOnAnyExample:Examples/OptimizedSwingsOnExample.*:Trot/CommonMistake.*:TimingSearch.AFlyingTrotCrossesAHalfMetreGapWhereverItLies:StonePlans.KeepEveryFootholdInsideItsStoneByTheMargin'
ctest --test-dir "$build" --output-on-failure -j2 --label-exclude script
echo "sanitizers: build $((built - start)) s, tests $(($(date +%s) - built)) s"
