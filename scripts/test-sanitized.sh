#!/usr/bin/env bash
# Builds everything with AddressSanitizer + UndefinedBehaviorSanitizer (GCC) into build-asan/
# (--corpus: the fuzz targets into build-asan-replay/) and runs the tests there. Any report fails its test: UB aborts, ASan aborts, leaks fail.
# Usage: scripts/test-sanitized.sh            the whole suite (~40 min on 2 cores, cold ccache)
#        scripts/test-sanitized.sh --corpus   only the fuzz-corpus replays (what CI runs;
#                                             docs/reliability.md)
set -euo pipefail
cd "$(dirname "$0")/.."
mode=all
case "${1:-}" in
  "") ;;
  --corpus) mode=corpus ;;
  *) echo "usage: $0 [--corpus]" >&2; exit 2 ;;
esac

bash scripts/install-deps.sh
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# The whole suite: GCC at -O1, as ASan recommends (compiles faster than -O3, runs fast enough).
# The corpus replays alone (CI): -O0, which compiles the libraries in ~60% of the time, and
# with clang when it is installed (scripts/install-deps.sh --test), whose front end compiles
# them in about half of GCC's time; the replays are a few seconds either way. GNU ld links
# there: gold warns about every ASan check symbol of clang's runtime. Separate folders, so
# neither rebuilds the other.
compiler=()
if [ "$mode" = corpus ]; then
  dir=build-asan-replay opt=-O0
  if command -v clang++-14 >/dev/null; then
    dir=build-asan-replay-clang
    compiler=(-DCMAKE_CXX_COMPILER=clang++-14 -DPASSFORGE_GOLD_LINKER=OFF)
  else
    echo "test-sanitized: clang++-14 not found, the replays build with GCC (slower)"
  fi
else
  dir=build-asan opt=-O1
fi
# No Python module: an ASan-built extension cannot load into the uninstrumented interpreter.
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DPASSFORGE_WERROR=ON \
  -DPASSFORGE_SANITIZE=address,undefined -DPASSFORGE_BUILD_BENCH=OFF -DPASSFORGE_BUILD_PYTHON=OFF \
  "${launcher[@]}" "${compiler[@]}" \
  -DCMAKE_CXX_FLAGS_RELEASE="$opt -DNDEBUG"

# Reports name our files; leaks in third-party libraries are suppressed (each explained in
# scripts/sanitizers/lsan.supp).
supp="$(pwd)/scripts/sanitizers"
# new_delete_type_mismatch=0: OpenImageIO 2.4's TextureSystem::destroy() deletes through the
# wrong type inside the library (lsan.supp says more); ASan cannot suppress that per library.
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=1:new_delete_type_mismatch=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
# clang's runtime looks for an unversioned llvm-symbolizer on PATH, which Debian's llvm-14
# does not install (only llvm-symbolizer-14); name it, so reports and suppressions see names.
if [ -z "${ASAN_SYMBOLIZER_PATH:-}" ] && [ -x /usr/lib/llvm-14/bin/llvm-symbolizer ]; then
  export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
fi

if [ "$mode" = corpus ]; then
  targets=(fuzz_scene fuzz_obj fuzz_gltf fuzz_recipe fuzz_thresholds fuzz_exr)
  # fuzz_python embeds the interpreter (an instrumented executable, unlike the module): built
  # and replayed when pybind11, python3-dev and numpy are installed (fuzz/CMakeLists.txt).
  # (grep without -q: one that stops reading early fails the pipe under pipefail.)
  if cmake --build "$dir" --target help | grep '^\.\.\. fuzz_python$' >/dev/null; then
    targets+=(fuzz_python)
  fi
  cmake --build "$dir" -j "$(nproc)" --target "${targets[@]}"
  ctest --test-dir "$dir" --output-on-failure -j "$(nproc)" --timeout 1500 -L fuzz-replay
else
  cmake --build "$dir" -j "$(nproc)"
  ctest --test-dir "$dir" --output-on-failure -j "$(nproc)" --timeout 1500
fi
