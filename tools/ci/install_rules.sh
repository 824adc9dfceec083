#!/usr/bin/env bash
# CI: a build configured without a backend installs none of its headers or
# libraries, and every installed header includes only installed headers.
# Configures (no build) with each backend off in turn, reads the generated
# install rules, and runs their header part into a temporary prefix.
set -euo pipefail
cd "$(dirname "$0")/../.."

# The installed headers of a configured build, copied under $2/include by
# running the file(INSTALL ...) rules whose destination is include/.
install_headers() {  # build prefix
  local script=$1/install_headers.cmake
  find "$1" -name cmake_install.cmake -exec awk '
    /file\(INSTALL DESTINATION "\$\{CMAKE_INSTALL_PREFIX\}\/include\// { copying = 1 }
    copying { print } copying && /\)$/ { copying = 0 }' {} + > "$script"
  cmake -DCMAKE_INSTALL_PREFIX="$2" -P "$script" > /dev/null
}
# Each kleg include of an installed header that names no installed header.
dangling_includes() {  # prefix
  local header line target
  while IFS= read -r header; do
    while IFS=: read -r line target; do
      [ -f "$1/include/$target" ] || echo "${header#"$1"/include/}:$line includes $target, which is not installed"
    done < <(grep -n -o -E '#include [<"]kleg/[^">]+[">]' "$header" | sed -E 's/#include [<"]([^">]+)[">]/\1/')
  done < <(find "$1/include" -name '*.h' | LC_ALL=C sort)
}

build=
trap 'rm -rf "$build"' EXIT
for backend in IPOPT:ipopt NLOPT:nlopt CERES:ceres; do
  option=${backend%%:*} folder=${backend##*:}
  build=$(mktemp -d)
  cmake -S . -B "$build" -G Ninja -DKLEG_WITH_${option}=OFF -DKLEG_BUILD_TESTS=OFF > /dev/null
  rules=$(find "$build" -name cmake_install.cmake -exec cat {} +)
  if grep -q -E "include/kleg/solvers/${folder}|libkleg_solver_${folder}" <<< "$rules"; then
    echo "install-rules: KLEG_WITH_${option}=OFF still installs solvers/${folder}"
    exit 1
  fi
  built=$(grep -o -E "include/kleg/solvers/[a-z]+" <<< "$rules" | sort -u | sed 's|.*/||' | tr '\n' ' ')
  echo "install-rules: KLEG_WITH_${option}=OFF installs the headers of: ${built}"
  grep -q "include/kleg/solvers/" <<< "$rules" || { echo "install-rules: no backend headers at all"; exit 1; }
  prefix=$build/prefix
  install_headers "$build" "$prefix"
  [ -f "$prefix/include/kleg/solvers/solver.h" ] || { echo "install-rules: the header rules installed no solver.h"; exit 1; }
  dangling=$(dangling_includes "$prefix")
  if [ -n "$dangling" ]; then
    echo "install-rules: KLEG_WITH_${option}=OFF installs headers that include headers it does not install:"
    echo "$dangling"
    exit 1
  fi
  echo "install-rules: its $(find "$prefix/include" -name '*.h' | wc -l) installed headers include only installed headers"
  rm -rf "$build"
done
