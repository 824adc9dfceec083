#!/usr/bin/env bash
# Checks that includes run one way only, the rule the build enforces with one
# include root per layer (docs/architecture.md):
#   core        includes kleg/core only
#   phases      includes kleg/core and kleg/phases
#   solvers/*.h includes core's nlp/, solve/ and modules/ and the solver
#               interface (solvers/*.h)
#   a backend   includes those and its own folder
#   replan      includes kleg/core, the Solver interface and the registry
#               (solvers/solver.h, solvers/solver_registry.h) and kleg/replan
#   tools/robot includes kleg/core and its own folder
#   tools/simulate includes kleg/core, kleg/replan (mpc's plant), the robot
#               layer's joint-space pass (tools/robot/joint_space_pass.h)
#               and its own folder
#   tools/session includes kleg/core, kleg/phases, the Solver interface and
#               the registry, the robot layer's table of entry points
#               (tools/robot/robot_module.h) and its own folder (the command
#               line and Python above it include anything)
# and that core's folders include only folders before their own in
# core_folders, lowest first. Prints the include graph between layers (and
# between core's folders with --core). Exit 1 on any rule broken, naming the
# file and line.
#   --core      also print the graph between core's folders
#   --order     print core_folders, one a line, and stop
#   --root DIR  check the tree at DIR instead of this repository's
set -euo pipefail

# Core's folders, lowest first: a file of one includes only its own folder
# and those before it (docs/architecture.md draws this order).
core_folders=(modules input nlp solve terrain model scenario blocks terrain_pass problem output diagnosis)

root="$(dirname "$0")/../.." show_core=
while [ $# -gt 0 ]; do
  case $1 in
    --core) show_core=1 ;;
    --order) printf '%s\n' "${core_folders[@]}"; exit 0 ;;
    --root) [ $# -ge 2 ] || { echo "layers: --root needs a folder" >&2; exit 2; }; root=$2; shift ;;
    *) echo "layers: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
cd "$root"

status=0
allowed() {  # layer-of-file target -> 0 if allowed
  local file=$1 target=$2
  case $file in
    core/*) [[ $target == core/* ]] ;;
    phases/*) [[ $target == core/* || $target == phases/* ]] ;;
    solvers/*/*)
      local own=${file#solvers/}; own=${own%%/*}
      [[ $target == core/nlp/* || $target == core/solve/* || $target == core/modules/* ||
         $target =~ ^solvers/[^/]+\.h$ || $target == solvers/$own/* ]] ;;
    solvers/*) [[ $target == core/nlp/* || $target == core/solve/* || $target == core/modules/* ||
                  $target =~ ^solvers/[^/]+\.h$ ]] ;;
    replan/*) [[ $target == core/* || $target == solvers/solver.h || $target == solvers/solver_registry.h ||
                 $target == replan/* ]] ;;
    tools/robot/*) [[ $target == core/* || $target == tools/robot/* ]] ;;
    tools/simulate/*) [[ $target == core/* || $target == replan/* || $target == tools/robot/joint_space_pass.h ||
                         $target == tools/simulate/* ]] ;;
    tools/session/*) [[ $target == core/* || $target == phases/* || $target == solvers/solver.h ||
                        $target == solvers/solver_registry.h || $target == tools/session/* ||
                        $target == tools/robot/robot_module.h ]] ;;
    *) true ;;
  esac
}
layer() {  # a path -> its layer name, in REPLY (no subshell: this runs per include)
  case $1 in
    core/*) REPLY=core ;;
    phases/*) REPLY=phases ;;
    solvers/*/*) REPLY=${1#solvers/}; REPLY="solvers/${REPLY%%/*}" ;;
    solvers/*) REPLY=solvers ;;
    replan/*) REPLY=replan ;;
    tools/robot/*) REPLY=tools/robot ;;
    tools/simulate/*) REPLY=tools/simulate ;;
    tools/session/*) REPLY=tools/session ;;
    *) REPLY=${1%%/*} ;;
  esac
}
folder() { REPLY=${1#core/}; [[ $REPLY == */* ]] && REPLY="core/${REPLY%%/*}" || REPLY=core; }  # in REPLY
declare -A rank  # core/<folder> -> its position in core_folders
for i in "${!core_folders[@]}"; do rank[core/${core_folders[$i]}]=$i; done

for name in "${core_folders[@]}"; do
  [ -d "core/$name" ] || { echo "layers: core/$name is in core_folders but not in the tree"; status=1; }
done
while IFS= read -r dir; do
  [ -n "${rank[$dir]:-}" ] || { echo "layers: $dir is a folder of core not in core_folders (tools/ci/layers.sh)"; status=1; }
done < <(find core -mindepth 1 -maxdepth 1 -type d | LC_ALL=C sort)

trees=()  # the folders of the tree to read (a --root tree may hold only some)
for tree in core phases solvers replan tools tests; do [ -d "$tree" ] && trees+=("$tree"); done
edges=$(mktemp); core_edges=$(mktemp)
trap 'rm -f "$edges" "$core_edges"' EXIT
# Every kleg include of the tree's sources as file:line:target, in one grep.
while IFS=: read -r file line target; do
  if ! allowed "$file" "$target"; then
    layer "$file"
    echo "layers: $file:$line includes kleg/$target, a layer above or beside $REPLY"
    status=1
  fi
  layer "$file"; from=$REPLY; layer "$target"
  echo "$from -> $REPLY" >> "$edges"
  if [[ $file == core/* && $target == core/* ]]; then
    folder "$file"; from=$REPLY; folder "$target"; to=$REPLY
    echo "$from -> $to" >> "$core_edges"
    from_rank=${rank[$from]:-} to_rank=${rank[$to]:-}
    if [ -z "$to_rank" ]; then
      echo "layers: $file:$line includes kleg/$target, in $to, a folder not in core_folders"
      status=1
    elif [ -n "$from_rank" ] && [ "$to_rank" -gt "$from_rank" ]; then
      echo "layers: $file:$line includes kleg/$target, above $from"
      status=1
    fi
  fi
done < <(find "${trees[@]}" -name '*.h' -o -name '*.cpp' -o -name '*.cpp.in' | LC_ALL=C sort |
         xargs -d '\n' grep -n -o -E '#include [<"]kleg/[^">]+[">]' /dev/null |
         sed -E 's/#include [<"]kleg\/([^">]+)[">]/\1/')

echo "include graph (count  from -> to):"
sort "$edges" | uniq -c | awk '$2 != $4'
if [ -n "$show_core" ]; then
  echo "between core's folders:"
  sort "$core_edges" | uniq -c | awk '$2 != $4'
fi
[ $status -eq 0 ] && echo "layers: every include runs one way"
exit $status
