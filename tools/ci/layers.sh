#!/usr/bin/env bash
# Checks that includes run one way only, the rule the build enforces with one
# include root per layer (docs/architecture.md):
#   core        includes kleg/core only
#   phases      includes kleg/core and kleg/phases
#   solvers/*.h includes core's nlp/ and solve/ and the solver interface (solvers/*.h)
#   a backend   includes those and its own folder
#   replan      includes kleg/core, the Solver interface and the registry
#               (solvers/solver.h, solvers/solver_registry.h) and kleg/replan
#   tools/session includes kleg/core, kleg/phases, the Solver interface and
#               the registry, and its own folder (the command line and Python
#               above it include anything)
# and prints the include graph between layers (and between core's folders
# with --core). Exit 1 on the first rule broken, naming the file and line.
set -euo pipefail
cd "$(dirname "$0")/../.."

status=0
includes() {  # file -> "line:target" for every kleg include
  grep -n -o -E '#include [<"]kleg/[^">]+[">]' "$1" | sed -E 's/#include [<"]kleg\/([^">]+)[">]/\1/' || true
}
allowed() {  # layer-of-file target -> 0 if allowed
  local file=$1 target=$2
  case $file in
    core/*) [[ $target == core/* ]] ;;
    phases/*) [[ $target == core/* || $target == phases/* ]] ;;
    solvers/*/*)
      local own=${file#solvers/}; own=${own%%/*}
      [[ $target == core/nlp/* || $target == core/solve/* || $target =~ ^solvers/[^/]+\.h$ ||
         $target == solvers/$own/* ]] ;;
    solvers/*) [[ $target == core/nlp/* || $target == core/solve/* || $target =~ ^solvers/[^/]+\.h$ ]] ;;
    replan/*) [[ $target == core/* || $target == solvers/solver.h || $target == solvers/solver_registry.h ||
                 $target == replan/* ]] ;;
    tools/session/*) [[ $target == core/* || $target == phases/* || $target == solvers/solver.h ||
                        $target == solvers/solver_registry.h || $target == tools/session/* ]] ;;
    *) true ;;
  esac
}
layer() {  # a path -> its layer name
  case $1 in
    core/*) echo core ;;
    phases/*) echo phases ;;
    solvers/*/*) local b=${1#solvers/}; echo "solvers/${b%%/*}" ;;
    solvers/*) echo solvers ;;
    replan/*) echo replan ;;
    tools/session/*) echo tools/session ;;
    *) echo "${1%%/*}" ;;
  esac
}
folder() { local p=${1#core/}; [[ $p == */* ]] && echo "core/${p%%/*}" || echo core; }

edges=$(mktemp); core_edges=$(mktemp)
trap 'rm -f "$edges" "$core_edges"' EXIT
while IFS= read -r file; do
  while IFS=: read -r line target; do
    [ -n "$target" ] || continue
    if ! allowed "$file" "$target"; then
      echo "layers: $file:$line includes kleg/$target, a layer above or beside $(layer "$file")"
      status=1
    fi
    echo "$(layer "$file") -> $(layer "$target")" >> "$edges"
    [[ $file == core/* && $target == core/* ]] && echo "$(folder "$file") -> $(folder "$target")" >> "$core_edges"
  done < <(includes "$file")
done < <(find core phases solvers replan tools tests -name '*.h' -o -name '*.cpp' -o -name '*.cpp.in' | LC_ALL=C sort)

echo "include graph (count  from -> to):"
sort "$edges" | uniq -c | awk '$2 != $4'
if [ "${1:-}" = "--core" ]; then
  echo "between core's folders:"
  sort "$core_edges" | uniq -c | awk '$2 != $4'
fi
[ $status -eq 0 ] && echo "layers: every include runs one way"
exit $status
