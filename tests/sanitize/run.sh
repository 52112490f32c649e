#!/usr/bin/env bash
# Builds what needs no DDS vendor (the pure libraries, the services' parts
# without DDS, their unit tests; with address,undefined also the fuzz
# targets) with clang and the sanitizers KIND, then runs it all with ctest.
# Any sanitizer report fails (-fno-sanitize-recover=all; ThreadSanitizer
# exits 66 after a report).
# usage: run.sh KIND SOURCE_DIR BUILD_DIR    KIND: address,undefined | thread
set -euo pipefail
kind=$1 source=$2 build=$3
fuzz=OFF
[ "$kind" = "address,undefined" ] && fuzz=ON
cmake -S "$source" -B "$build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DWINDPITCH_LIBRARIES_ONLY=ON -DWINDPITCH_SANITIZE="$kind" -DWINDPITCH_FUZZ="$fuzz" >"$build.configure.log" 2>&1 ||
  { cat "$build.configure.log"; exit 1; }
cmake --build "$build" -j"$(nproc)" 2>&1 | grep -E "error|warning" -A3 || true
cmake --build "$build" -j"$(nproc)" >/dev/null  # fails here if the build did
cd "$build"
export UBSAN_OPTIONS=print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1 TSAN_OPTIONS=second_deadlock_stack=1
exec ctest -j"$(nproc)" --output-on-failure
