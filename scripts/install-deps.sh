#!/usr/bin/env bash
# Installs the Debian 12 packages passforge needs, only those that are missing.
# Without arguments: what building and running passforge needs (the quickstart). --test adds
# what the test suite and benchmarks need: GoogleTest, Google Benchmark, the OIIO/OCIO
# command-line tools the tests compare against, a local Slurm cluster, Blender (glTF exports
# from a real client), Chromium (the HTML diff report is loaded in it headless), and pybind11
# with the system Python's headers and numpy for the Python module (docs/python.md).
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libembree-dev libopenimageio-dev libopencolorio-dev libopenexr-dev libtbb-dev
  libdeflate-dev
  libtinyobjloader-dev libtinygltf-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  python3-imath fonts-dejavu-core
)
if [ "${1:-}" = "--test" ]; then
  packages+=(libgtest-dev libgmock-dev libbenchmark-dev openimageio-tools opencolorio-tools time
             blender chromium
             slurm-wlm munge pybind11-dev python3-dev python3-numpy)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
