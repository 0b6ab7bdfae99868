#!/usr/bin/env bash
# Installs the Debian 12 packages passforge needs, only those that are missing.
# Usage: scripts/install-deps.sh [--test | --test-build | --test-tools]
#   (none)        what building and running passforge needs (the quickstart);
#   --test        everything the test suite and benchmarks need: --test-build and --test-tools;
#   --test-build  what configuring and building them needs: GoogleTest, Google Benchmark,
#                 the OIIO/OCIO command-line tools the tests compare against (found at
#                 configure time), pybind11 with the system Python's headers and numpy for the
#                 Python module (docs/python.md), and clang for the sanitized fuzz-corpus
#                 replays (scripts/test-sanitized.sh --corpus);
#   --test-tools  the real clients the tests drive only when they run: a local Slurm cluster,
#                 Blender (glTF exports, reading our EXRs, its Cryptomatte node) and Chromium
#                 (the HTML diff report is loaded in it headless). scripts/test.sh installs
#                 these while the code compiles.
set -euo pipefail

base=(
  cmake g++ make pkg-config
  libembree-dev libopenimageio-dev libopencolorio-dev libopenexr-dev libtbb-dev
  libdeflate-dev
  libtinyobjloader-dev libtinygltf-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  python3-imath fonts-dejavu-core
)
# libclang-rt-14-dev: clang-14's sanitizer runtimes (libclang_rt.asan*.a), which the sanitized
# replays link; clang-14 only recommends it, and --no-install-recommends leaves it out.
# llvm-14: llvm-symbolizer, without which clang's sanitizer reports show bare addresses and
# LeakSanitizer's suppressions by function name (scripts/sanitizers/lsan.supp) cannot match.
test_build=(libgtest-dev libgmock-dev libbenchmark-dev openimageio-tools opencolorio-tools time
            pybind11-dev python3-dev python3-numpy clang-14 libclang-rt-14-dev llvm-14)
test_tools=(blender chromium slurm-wlm munge)

case "${1:-}" in
  "") packages=("${base[@]}") ;;
  --test) packages=("${base[@]}" "${test_build[@]}" "${test_tools[@]}") ;;
  --test-build) packages=("${base[@]}" "${test_build[@]}") ;;
  --test-tools) packages=("${test_tools[@]}") ;;
  *) echo "usage: $0 [--test | --test-build | --test-tools]" >&2; exit 2 ;;
esac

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
