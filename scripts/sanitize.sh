#!/usr/bin/env bash
# Builds the test binaries under AddressSanitizer and UndefinedBehaviorSanitizer (GCC, -O1 with frame pointers) in a
# build directory of their own and runs the `unit` and `db` tests (tests/test_kinds.cmake) in it; a report stops the
# test that made it. Prints the time each part took.
#   bash scripts/sanitize.sh        (make sanitize; SANITIZE_BUILD=dir, JOBS=n)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${SANITIZE_BUILD:-build-sanitize}"
jobs="${JOBS:-2}"
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
started=$(date +%s)
if [ ! -f "$build/CMakeCache.txt" ]; then
  # GCC's warnings change under the sanitizers' instrumentation (e.g. -Wmaybe-uninitialized); the plain build keeps
  # them errors.
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Debug -DVANTAGE_WERROR=OFF -DCMAKE_CXX_FLAGS="-O1 $flags" \
    -DCMAKE_C_FLAGS="-O1 $flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" >/dev/null
fi
# Only the test binaries (and what they link): the services' own binaries run in the `process` tests, not here.
mapfile -t binaries < <(cmake --build "$build" --target help | sed -n 's/^\.\.\. \(vantage_[a-z_]*_tests\)$/\1/p')
cmake --build "$build" -j"$jobs" --target "${binaries[@]}"
built=$(date +%s)
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir "$build" -L 'unit|db' -LE 'process|integration|browser' -j"$jobs" --output-on-failure --timeout 1800
finished=$(date +%s)
echo "sanitize: build $((built - started)) s, unit and db tests $((finished - built)) s"
