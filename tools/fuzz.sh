#!/usr/bin/env bash
# The readers of user files under libFuzzer (fuzz/): builds the harnesses with clang into build-fuzz,
# seeds each with the shipped files it reads, runs each for SECONDS (default 60), and prints the
# executions per second. A crash, leak, sanitizer report or hang leaves its input in
# build-fuzz/findings/<harness>/ and makes the script exit 1; turn each into a regression test (its input
# goes into tests/data/fuzz_findings/, which seeds the next runs). The seed is fixed (-seed=1) so a run
# that finds something finds it again.
# Usage: tools/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}

if ! command -v clang++ >/dev/null || ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  [ "$(id -u)" = 0 ] || { echo "fuzz.sh: clang and libFuzzer are missing; run as root to install them" >&2; exit 2; }
  apt-get install -y -q --no-install-recommends clang libclang-rt-dev >/dev/null
fi

build=build-fuzz
cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVESSELSIM_FUZZ=ON \
  -DVESSELSIM_BUILD_TESTS=OFF -DVESSELSIM_BUILD_BENCH=OFF -DVESSELSIM_BUILD_PYTHON=OFF >/dev/null
harnesses=(scenario_loader vessel_file mesh_file csv_reader)
cmake --build "$build" -j"$(nproc)" --target "${harnesses[@]/#/vesselsim_fuzz_}"

# Seeds: what each reader is given in real use. The mesh harness takes the extension from its first
# byte (0 obj, 1 stl, 2 ply, 3 off, 4 gltf).
seed() { mkdir -p "$build/corpus/$1"; }
seed scenario_loader && cp scenarios/*.yaml sweeps/*.yaml tests/data/fuzz_findings/*.yaml "$build/corpus/scenario_loader/"
seed vessel_file && cp assets/vessels/*.yaml "$build/corpus/vessel_file/"
seed mesh_file && for f in assets/meshes/*.obj tests/data/fuzz_findings/*.obj; do { printf '\x00'; cat "$f"; } > "$build/corpus/mesh_file/$(basename "$f")"; done
seed csv_reader && cp assets/standards/*.csv tests/data/*.csv "$build/corpus/csv_reader/"

status=0
for h in "${harnesses[@]}"; do
  mkdir -p "$build/findings/$h"
  log="$build/findings/$h.log"
  # (.ci/lsan.supp: what libsimavr and assimp leak on their own, each with its reason)
  if LSAN_OPTIONS=suppressions="$PWD/.ci/lsan.supp" ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      "$build/fuzz/vesselsim_fuzz_$h" "$build/corpus/$h" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -max_len=65536 -seed=1 -print_final_stats=1 -artifact_prefix="$build/findings/$h/" >"$log" 2>&1; then
    runs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo 0)
    corpus=$(ls "$build/corpus/$h" | wc -l)
    echo "fuzz $h: $runs inputs in $seconds s ($((runs / seconds)) exec/s), corpus $corpus, no findings"
  else
    echo "fuzz $h: FINDING (input in $build/findings/$h/, log $log):" >&2
    grep -E 'ERROR|finding:|SUMMARY|timeout|Test unit written' "$log" | head -8 >&2
    status=1
  fi
done
exit $status
