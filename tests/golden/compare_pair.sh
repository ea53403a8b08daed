#!/usr/bin/env bash
# compare_pair.sh GOLDEN_A GOLDEN_B GENERATOR: GENERATOR A B must rewrite both bit-identically.
set -euo pipefail
a=$1 b=$2 gen=$3
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
"$gen" "$d/a" "$d/b"
cmp "$a" "$d/a" && cmp "$b" "$d/b" && echo "bitwise equal: $a $b"
