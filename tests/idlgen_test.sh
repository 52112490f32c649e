#!/usr/bin/env bash
# tools/idlgen refuses IDL that would break cross-vendor interoperability or
# the plain-data samples, naming the file and line, and accepts the real IDL.
set -uo pipefail
python=$1 idlgen=$2 idl=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

expect_rejected() {  # name, expected message part, IDL body
  printf 'module m {\n%s\n};\n' "$3" > "$work/$1.idl"
  if out=$("$python" "$idlgen" "$work/$1.idl" --out "$work/out" 2>&1); then
    echo "FAIL $1: accepted"; failures=$((failures + 1))
  elif ! grep -q -- "$2" <<<"$out" || ! grep -q "$1.idl:" <<<"$out"; then
    echo "FAIL $1: message '$out' lacks '$2' or the file:line"; failures=$((failures + 1))
  else
    echo "ok   $1: $out"
  fi
}

expect_rejected not_final "must be @final" '  struct S {
    long a;
  };'
expect_rejected unbounded_string "unbounded strings" '  @final struct S {
    string name;
  };'
expect_rejected float_key "a key must be" '  @final struct S {
    @key double x;
  };'
expect_rejected sequence "not supported" '  @final struct S {
    sequence<long> xs;
  };'

if "$python" "$idlgen" "$idl" --out "$work/real"; then
  echo "ok   the project IDL is accepted"
else
  echo "FAIL the project IDL is rejected"; failures=$((failures + 1))
fi
echo "$((5 - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
