#!/usr/bin/env bash
# The wheel, whole: built by pip from the source tree (scikit-build-core,
# its build tree build-wheel kept, so a second build only relinks what
# changed; the build compiles through ccache with the compiler of the
# project's own build, `c++`, so after that build little is compiled), installed into a fresh venv from local wheel files alone
# (--no-index: .venv/wheels, which tools/install-deps.sh fills), and its
# `kleg` command run there: --version, a plan without matplotlib (a clear
# line, no figures), then with the plots extra (figures drawn), kleg view
# and a two-point kleg sweep.
#
#   wheel_test.sh SOURCE_DIR WORK_DIR build   only build the wheel into WORK_DIR/wheelhouse
#   wheel_test.sh SOURCE_DIR WORK_DIR         build it (cached) and test it in WORK_DIR/wheel-venv
set -euo pipefail
source_dir=$(cd "$1" && pwd)
work=$2
mode=${3:-all}
python=$source_dir/.venv/bin/python
wheels=$source_dir/.venv/wheels
started=$SECONDS

fail() { echo "wheel_test: FAILED: $*" >&2; exit 1; }
step() { echo "wheel_test: [$((SECONDS - started)) s] $*"; }

mkdir -p "$work"
work=$(cd "$work" && pwd)
rm -rf "$work/wheelhouse"
step "building the wheel (build tree $source_dir/build-wheel)"
# pip would otherwise hand CMake the compiler its Python was built with
# (x86_64-linux-gnu-g++), another name than the project build's, and ccache
# would share nothing between the two.
CXX=${CXX:-c++} CC=${CC:-cc} CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-2} \
  "$python" -m pip wheel -q --disable-pip-version-check \
  --no-build-isolation --no-deps -w "$work/wheelhouse" "$source_dir" > "$work/wheel_build.log" 2>&1 \
  || { tail -30 "$work/wheel_build.log"; fail "pip wheel did not build the wheel"; }
wheel=$(ls "$work"/wheelhouse/kleg-*.whl)
step "built $(basename "$wheel")"
listing=$(unzip -l "$wheel")
for file in kleg/bin/kleg kleg/plot/kleg_plot.py kleg/share/kleg_viewer.html; do
  grep -q " $file\$" <<< "$listing" || fail "the wheel has no $file"
done
[ "$mode" = build ] && exit 0

venv=$work/wheel-venv
rm -rf "$venv" "$work/wheel-runs"
"$python" -m venv "$venv"
install() { "$venv/bin/python" -m pip install -q --disable-pip-version-check --no-index \
              --find-links "$work/wheelhouse" --find-links "$wheels" "$@"; }
install kleg
step "installed kleg into a fresh venv, without the plots extra"
kleg=$venv/bin/kleg
runs=$work/wheel-runs
mkdir -p "$runs"
cd "$runs"  # no source tree nearby: the command finds all it needs in the venv

version=$("$kleg" --version)
expected=$(sed -n 's/^version = "\(.*\)"/\1/p' "$source_dir/pyproject.toml")
[[ "$version" == *"$expected"* ]] || fail "kleg --version said '$version', not $expected"
step "kleg --version: $version"

set +e
"$kleg" plan "$source_dir/examples/quadruped_trot.yaml" --out bare --quiet 2> bare.err
status=$?
set -e
cat bare.err
[ "$status" -eq 0 ] || fail "kleg plan without matplotlib exited $status"
grep -q "plots skipped: matplotlib and jsonschema are not installed in $venv/bin/python (pip install 'kleg\[plots\]'" bare.err \
  || fail "no line saying that the plots extra is missing"
[ -f bare/solution.json ] || fail "kleg plan wrote no solution.json"
! ls bare/*.png > /dev/null 2>&1 || fail "figures drawn without matplotlib"
step "kleg plan without matplotlib: the plan written, the line above, no figure"

install "kleg[plots]"
"$venv/bin/python" -c "import matplotlib, jsonschema" || fail "the plots extra did not install matplotlib and jsonschema"
step "installed the plots extra"
"$kleg" plan "$source_dir/examples/quadruped_trot.yaml" --out D --quiet
for figure in com momentum forces feet top_view side_view; do
  [ -s "D/$figure.png" ] || fail "kleg plan drew no D/$figure.png"
done
step "kleg plan: $(ls D/*.png | wc -l) figures drawn"

rm -f D/plan.html
"$kleg" view D/solution.json
grep -q "<html" D/plan.html || fail "kleg view wrote no D/plan.html"
step "kleg view: D/plan.html written"

"$kleg" sweep "$source_dir/examples/quadruped_trot.yaml" --grid robot.mass=10,12 --workers 2 --quiet --out S
[ "$(wc -l < S/sweep.csv)" -eq 3 ] || fail "kleg sweep wrote no table of two points"
step "kleg sweep: two points planned by the venv's kleg package"
echo "wheel_test: passed in $((SECONDS - started)) s"
