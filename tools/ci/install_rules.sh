#!/usr/bin/env bash
# CI: a build configured without a backend installs none of its headers or
# libraries. Configures (no build) with each backend off in turn and reads
# the generated install rules.
set -euo pipefail
cd "$(dirname "$0")/../.."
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
  rm -rf "$build"
done
