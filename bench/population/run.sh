#!/bin/sh
# The population benchmark (issue 19): scenes of every family of `pabt generate scene`, run
# over seeds under both executives with `pabt batch`, summarised with `pabt summarize` and per
# family (family_table.sh). bench/README.md, "The population benchmark", has the figures.
#
#   bench/population/run.sh [SCENE_SEEDS [RUN_SEEDS [OUT]]]
#   bench/population/run.sh 1..20 1..5 out/population     # 200 scenes x 5 seeds x 2 = 2000 runs
#
# Environment: PABT (default build/executive/pabt), JOBS (default 2).
set -eu
PABT=${PABT:-build/executive/pabt}
SCENES=${1:-1..20}
RUNS=${2:-1..5}
OUT=${3:-out/population}
JOBS=${JOBS:-2}
here=$(dirname "$0")

lo=${SCENES%..*}
hi=${SCENES#*..}
rm -rf "$OUT/scenes"
mkdir -p "$OUT/scenes"
for family in $("$PABT" generate scene --list-families | cut -f1); do
  for s in $(seq "$lo" "$hi"); do
    "$PABT" generate scene --family "$family" --seed "$s" \
      -o "$OUT/scenes/${family}_s$(printf %03d "$s").yaml"
  done
done
"$PABT" validate "$OUT"/scenes/*.yaml
echo "$(ls "$OUT"/scenes/*.yaml | wc -l) scenes in $OUT/scenes" >&2

start=$(date +%s)
"$PABT" batch "$OUT/scenes" --seeds "$RUNS" --executive both -j "$JOBS" -o "$OUT/results.jsonl"
end=$(date +%s)
echo "$(wc -l < "$OUT/results.jsonl") runs, $((end - start)) s wall, -j $JOBS" | tee "$OUT/wall.txt"

"$PABT" summarize "$OUT/results.jsonl" --markdown > "$OUT/summary.md"
"$here/family_table.sh" "$OUT/results.jsonl" > "$OUT/families.md"
cat "$OUT/families.md"
