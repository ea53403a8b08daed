#!/usr/bin/env bash
# check-no-heap.sh NM FIRMWARE SYMBOL...: fails if the linked firmware defines or references
# any heap entry point (the second proof next to the --wrap link guard of target.cmake).
set -euo pipefail
nm=$1 firmware=$2; shift 2
found=$("$nm" "$firmware" | awk '{print $NF}' | grep -Fx -f <(printf '%s\n' "$@" | sed 's/^/&/'; printf '%s\n' "$@" | sed 's/^/__wrap_/') || true)
if [ -n "$found" ]; then
  echo "heap symbols in $(basename "$firmware"):"; echo "$found"; exit 1
fi
echo "$(basename "$firmware"): none of $# heap entry points present ($("$nm" "$firmware" | wc -l) symbols checked)"
