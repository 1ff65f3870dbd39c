#!/bin/sh
# Per-family tables of a population batch (bench/population/run.sh): a scene's family is its
# name without the "_sNNN" suffix that `pabt generate scene` gives it. Needs jq.
#
#   bench/population/family_table.sh results.jsonl... > families.md
set -eu
command -v jq > /dev/null || { echo "family_table.sh: needs jq (apt-get install jq)" >&2; exit 2; }

echo "| family | executive | runs | expected outcome | time_limit | unachievable | error | other miss | wall med (s) |"
echo "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
jq -s -r '
  def median: sort | if length == 0 then null else .[(length - 1) / 2 | floor] end;
  def pct(a; b): if b == 0 then "-" else "\((1000 * a / b | round) / 10) %" end;
  map(. + {family: (.scenario | sub("_s[0-9]+$"; ""))})
  | group_by([.family, .executive])[]
  | . as $g
  | ($g | length) as $n
  | ($g | map(select(.success)) | length) as $ok
  | ($g | map(select(.success | not)) ) as $miss
  | "| \($g[0].family) | \($g[0].executive) | \($n) | \(pct($ok; $n)) (\($ok)) | \($miss | map(select(.outcome == "time_limit")) | length) | \($miss | map(select(.outcome == "unachievable")) | length) | \($miss | map(select(.outcome == "error")) | length) | \($miss | map(select(.outcome != "time_limit" and .outcome != "unachievable" and .outcome != "error")) | length) | \($g | map(.wall_seconds) | median | . * 100 | round / 100) |"
' "$@"
echo
jq -s -r '
  def pct(a; b): if b == 0 then "-" else "\((1000 * a / b | round) / 10) %" end;
  (map(select(.executive == "pabt")) | length) as $p
  | (map(select(.executive == "pabt" and .success)) | length) as $pok
  | (map(select(.executive == "replan")) | length) as $r
  | (map(select(.executive == "replan" and .success)) | length) as $rok
  | "All families: pabt \(pct($pok; $p)) of \($p) runs, replan \(pct($rok; $r)) of \($r) runs; time_limit: pabt \(map(select(.executive == "pabt" and .outcome == "time_limit")) | length), replan \(map(select(.executive == "replan" and .outcome == "time_limit")) | length)."
' "$@"
echo
echo "Runs that missed the expected outcome:"
echo
echo "| scene | seed | executive | outcome (expected) | sim time (s) | named condition or error |"
echo "| --- | ---: | --- | --- | ---: | --- |"
jq -s -r '
  map(select(.success | not)) | sort_by(.scenario, .executive, .seed)[]
  # Simulated time to 0.1 s, as the runs report it (a float sum prints 28.599999999999998).
  | "| \(.scenario) | \(.seed) | \(.executive) | \(.outcome) (\(.expected_outcome)) | \(if .sim_time == null then "-" else (.sim_time * 10 | round / 10) end) | \(.unachievable_condition // .error // "-") |"
' "$@"
