#!/usr/bin/env bash
# The button experiment over the strength of the training covariance prior (docs/experiments.md,
# "The covariance prior"): for each (nu, rho), train from the fixture demonstrations and
# reproduce conditions 1-4b; prints one markdown row per prior and variant: pressed or not, and
# the force RMSE (N) of each condition.
#   toolchain/report/prior-sweep.sh [CLI] [OUT_DIR]   (CLI default: build/golden/bin/incontact)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cli=${1:-$root/build/golden/bin/incontact}
out=${2:-$root/out/prior-sweep}
mkdir -p "$out"
echo "| nu | rho | variant | 1 | 2 | 3 | 4a | 4b | paper's pattern |"
echo "|---|---|---|---|---|---|---|---|---|"
for prior in "1 1e-3" "1 1e-2" "10 1e-2" "30 1e-2" "100 1e-2" "300 1e-2" "1000 1e-2" "3000 1e-2" "100 1e-1"; do
  set -- $prior
  dir="$out/nu$1-rho$2"
  "$cli" experiment button --demos "$root/fixtures/demos/button" --out "$dir" --no-plots --quiet \
    --covariance-prior "$1" --covariance-prior-relative "$2" >/dev/null
  # table.csv: condition,variant,position,orientation,force,success,...
  awk -F, -v nu="$1" -v rho="$2" '
    NR > 1 && ($2 == "commanded" || $2 == "occupancy" || $2 == "bounded") {
      cell[$2, $1] = ($6 ? "**yes**" : "no") sprintf(" %.2f", $5); ok[$2, $1] = $6; force[$2, $1] = $5
    }
    END {
      n = split("commanded occupancy bounded", vs, " ")
      for (k = 1; k <= n; ++k) {
        v = vs[k]
        outcome = !ok[v, "1"] && !ok[v, "2"] && ok[v, "3"] && ok[v, "4a"] && ok[v, "4b"]
        order = force[v, "3"] < force[v, "2"] && force[v, "2"] < force[v, "1"]
        pattern = outcome ? (order ? "outcomes and force order" : "outcomes") : "-"
        printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", nu, rho, v, cell[v, "1"], cell[v, "2"],
               cell[v, "3"], cell[v, "4a"], cell[v, "4b"], pattern
      }
    }' "$dir/table.csv"
done
