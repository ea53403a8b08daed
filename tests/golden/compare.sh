#!/usr/bin/env bash
# compare.sh GOLDEN COMMAND... : runs COMMAND with @OUT@ replaced by a fresh file, and
# requires that file to equal GOLDEN byte for byte.
set -euo pipefail
golden=$1; shift
out=$(mktemp)
trap 'rm -f "$out"' EXIT
args=()
for a in "$@"; do args+=("${a//@OUT@/$out}"); done
"${args[@]}" >/dev/null
if ! cmp -s "$golden" "$out"; then
  echo "golden mismatch: $golden"
  diff <(head -c 4000 "$golden") <(head -c 4000 "$out") | head -20
  exit 1
fi
echo "bitwise equal: $golden ($(wc -c <"$golden") bytes)"
