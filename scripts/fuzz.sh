#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (Debian's clang, ASan + UBSan) in a build directory of their own and
# runs each for FUZZ_SECONDS (default 20) from its seeds in tests/fuzz/corpus/<target>, after replaying every input
# kept in tests/fuzz/regressions/<target>. A finding stops the run with its input under <build>/findings/<target>/;
# once fixed, keep that input in tests/fuzz/regressions/<target>/. Prints the executions per target.
#   FUZZ_SECONDS=600 bash scripts/fuzz.sh      (make fuzz FUZZ_SECONDS=600)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${FUZZ_SECONDS:-20}"
build="${FUZZ_BUILD:-build-fuzz}"
jobs="${JOBS:-2}"
targets=(fuzz_point_cloud_codec fuzz_thermal_shot_codec fuzz_ply_reader fuzz_map_snapshot fuzz_request_target
  fuzz_mission_settings_json fuzz_pcd_reader fuzz_xyz_reader fuzz_obj_reader fuzz_stl_reader fuzz_mesh_side_file)

sanitizers="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined"
if [ ! -f "$build/CMakeCache.txt" ]; then
  # Warnings stay errors in the GCC build; clang's -Wconversion also counts sign changes, which GCC's does not.
  CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVANTAGE_FUZZ=ON -DVANTAGE_WERROR=OFF \
    -DCMAKE_C_FLAGS="$sanitizers" -DCMAKE_CXX_FLAGS="$sanitizers" >/dev/null
fi
cmake --build "$build" -j"$jobs" --target vantage_fuzzers

printf '%-28s %12s %8s %10s\n' target executions seconds corpus
for target in "${targets[@]}"; do
  work="$(mktemp -d)"
  findings="$build/findings/$target"
  mkdir -p "$findings"
  regressions="tests/fuzz/regressions/$target"
  if [ -d "$regressions" ] && [ -n "$(ls -A "$regressions")" ]; then
    if ! "$build/fuzz/$target" "$regressions"/* >"$work/regressions.log" 2>&1; then
      echo "$target: a kept regression input fails again"
      tail -40 "$work/regressions.log"
      exit 1
    fi
  fi
  # New inputs go to the temporary folder (the first one named), the seeds stay as they are.
  if ! "$build/fuzz/$target" -max_total_time="$seconds" -seed=1 -timeout=10 -rss_limit_mb=2048 \
    -malloc_limit_mb=1024 -print_final_stats=1 -artifact_prefix="$findings/" "$work" "tests/fuzz/corpus/$target" \
    >"$work/log" 2>&1; then
    echo "$target: a finding; its input is in $findings/"
    tail -60 "$work/log"
    exit 1
  fi
  executions="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/log" | grep -o '[0-9]*$' || echo '?')"
  printf '%-28s %12s %8s %10s\n' "$target" "$executions" "$seconds" "$(ls "$work" | wc -l)"
  rm -rf "$work"
done
