#!/usr/bin/env bash
# Runs one libFuzzer target for SECONDS on its committed corpus; new inputs
# and any crash go to WORK_DIR. Fails on a crash, a leak, undefined
# behaviour, a timeout (10 s on one input) or 2 GB of memory.
# usage: run_fuzz.sh TARGET CORPUS_DIR SECONDS WORK_DIR
set -euo pipefail
target=$1 corpus=$2 seconds=$3 work=$4
rm -rf "$work"
mkdir -p "$work/new"
cd "$work"
exec "$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -error_exitcode=1 -print_final_stats=1 \
  -artifact_prefix="$work/" "$work/new" "$corpus"
