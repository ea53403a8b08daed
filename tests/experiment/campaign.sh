#!/usr/bin/env bash
# A short campaign (seeds 12..14) regenerates fixtures/golden/campaign/short/campaign.csv
# bitwise and has the outcomes the full campaign gives these seeds (variant default: conditions
# 1 and 2 not pressed, 3, 4a, 4b pressed); the same runs emitted as a job file and run under
# GNU parallel, then collected, give the same rows.
# usage: campaign.sh INCONTACT_CLI SOURCE_DIR WORK_DIR
set -euo pipefail
cli=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cd "$src"
"$cli" campaign button --seeds 12..14 --jobs 2 --out "$work/direct" --no-plots > "$work/direct.log" 2>&1 || {
  cat "$work/direct.log"; echo "FAIL: the short campaign does not meet its targets"; exit 1; }
cmp "$work/direct/campaign.csv" "$src/fixtures/golden/campaign/short/campaign.csv" || {
  echo "FAIL: campaign.csv does not regenerate bitwise"; exit 1; }
for seed in 12 13 14; do
  got=$(awk -F, -v s="$seed" '$1 == s && $3 == "default" { printf "%s:%s ", $2, $7 }' "$work/direct/campaign.csv")
  [ "$got" = "1:0 2:0 3:1 4a:1 4b:1 " ] || { echo "FAIL: seed $seed, default: $got"; exit 1; }
done
grep -q "| condition 3 presses in >= 3/3 (95 %) | 3/3" "$work/direct/CAMPAIGN.md" || { echo "FAIL: CAMPAIGN.md"; exit 1; }
# A seed whose teaching failed is its own category, not an unfinished run.
mkdir -p "$work/direct/s15" && echo "incontact teach: 1 of 4 demonstrations failed" > "$work/direct/s15/teach.log"
mkdir -p "$work/direct/s16"
"$cli" campaign button --collect "$work/direct" --no-plots > "$work/gaps.log" 2>&1 || true
grep -q "^Seeds whose demonstrations failed .*: s15$" "$work/direct/CAMPAIGN.md" &&
  grep -q "^Unfinished runs .*: s16$" "$work/direct/CAMPAIGN.md" &&
  grep -qE "NOT +every demonstration set taught: 1 failed" "$work/gaps.log" || {
  cat "$work/gaps.log"; echo "FAIL: the failed teaching of s15 is not its own category"; exit 1; }

command -v parallel >/dev/null || { echo "GNU parallel (Debian package parallel) is not installed"; exit 1; }
"$cli" campaign button --seeds 12..13 --out "$work/parallel" --emit-jobs "$work/jobs.txt" > /dev/null
[ "$(wc -l < "$work/jobs.txt")" -eq 2 ] || { echo "FAIL: jobs.txt has not 2 lines"; exit 1; }
parallel --will-cite -j 2 < "$work/jobs.txt"
"$cli" campaign button --collect "$work/parallel" --no-plots > "$work/collect.log" 2>&1 || true
diff <(grep -E '^1[23],' "$work/direct/campaign.csv") <(grep -E '^1[23],' "$work/parallel/campaign.csv") || {
  echo "FAIL: the GNU parallel runs differ from the direct ones"; exit 1; }
echo "campaign: 3 seeds bitwise, outcomes as the full campaign, GNU parallel runs identical"
