#!/usr/bin/env bash
# docs/topics.md shows the output of `windpitch topics` between its markers:
# fails when the QoS table in the docs and the one in the code differ.
set -euo pipefail
windpitch=$1 doc=$2
expected=$("$windpitch" topics)
actual=$(sed -n '/<!-- windpitch topics: begin -->/,/<!-- windpitch topics: end -->/p' "$doc" | sed '1d;$d')
if [ "$expected" != "$actual" ]; then
  echo "docs/topics.md is out of date; replace its table with the output of 'windpitch topics':"
  diff <(echo "$actual") <(echo "$expected") || true
  exit 1
fi
echo "docs/topics.md matches windpitch topics"
