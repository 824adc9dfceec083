#!/usr/bin/env bash
# Installs the Debian 12 packages kleg builds, plots and views plans with, only
# those missing; then the Python environment .venv of the kleg module
# (tools/python/requirements.txt, exact versions), unless it is up to date.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

packages=(
  build-essential cmake ninja-build pkg-config
  ccache  # a second build tree of the sources (the wheel's) compiles from the first's objects
  libeigen3-dev libnlopt-cxx-dev libceres-dev coinor-libipopt-dev libompl-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libyaml-cpp-dev libgtest-dev libcli11-dev nlohmann-json3-dev
  libssl-dev  # libcrypto: SHA-256, the fingerprint of a URDF (the derived robots' cache, kleg view)
  rapidjson-dev  # kleg view checks a solution against docs/schema with its SchemaValidator
  zlib1g-dev libexpat1-dev  # kleg view finds a robot's meshes in its URDF and gzips them into the page
  python3-matplotlib
  python3-jsonschema  # the plotting package checks a solution against docs/schema
  python3-venv python3-dev  # .venv and the headers the kleg module builds against
  chromium  # the viewer's browser test
)
# node and npm build the viewer page (tools/viewer/build.sh); a node installed
# otherwise (with its own npm) is kept: Debian's npm would conflict with it.
command -v node >/dev/null || packages+=(nodejs)
command -v npm >/dev/null || packages+=(npm)
packages+=("$@")  # extra packages a caller needs (e.g. clang for the fuzzer)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
else
  as_root=()
  [ "$(id -u)" -eq 0 ] || as_root=(sudo)
  echo "install-deps: installing ${missing[*]}"
  "${as_root[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The Python packages, from the package registry into .venv; the copy of the
# requirements kept inside it says what it holds.
venv=$root/.venv
requirements=$root/tools/python/requirements.txt
if cmp -s "$requirements" "$venv/kleg-requirements.txt"; then
  echo "install-deps: .venv up to date"
else
  echo "install-deps: making .venv from tools/python/requirements.txt"
  /usr/bin/python3 -m venv "$venv"
  "$venv/bin/python" -m pip install -q --disable-pip-version-check -r "$requirements"
  cp "$requirements" "$venv/kleg-requirements.txt"
fi

# Pinned packages installed into the same .venv beside requirements.txt
# (not into .venv/wheels, which the kleg wheel's own test installs from),
# unless the copy of the pins kept inside it says they are there.
install_pins() {  # NAME (tools/python/NAME.txt) WHAT (for the messages)
  local pins=$root/tools/python/$1.txt
  if cmp -s "$pins" "$venv/kleg-$1.txt"; then
    echo "install-deps: $2 up to date"
  else
    echo "install-deps: installing tools/python/$1.txt into .venv"
    "$venv/bin/python" -m pip install -q --disable-pip-version-check -r "$pins"
    cp "$pins" "$venv/kleg-$1.txt"
  fi
}
# The robot packages: Pinocchio and the robot descriptions.
install_pins robots "robot packages"
# MuJoCo: kleg simulate links the C library its wheel carries.
install_pins simulate "simulation packages"

# The same packages as wheel files in .venv/wheels, for the wheel's test
# (tools/ci/wheel_test.sh), which installs kleg into a fresh venv from them
# with pip's --no-index.
if cmp -s "$requirements" "$venv/wheels/kleg-requirements.txt"; then
  echo "install-deps: .venv/wheels up to date"
else
  echo "install-deps: downloading the wheels of tools/python/requirements.txt into .venv/wheels"
  "$venv/bin/python" -m pip download -q --disable-pip-version-check --only-binary :all: -d "$venv/wheels" \
    -r "$requirements"
  cp "$requirements" "$venv/wheels/kleg-requirements.txt"
fi
