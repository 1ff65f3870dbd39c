#!/bin/sh
# The population benchmark (issue 19): scenes of every family of `pabt generate scene`, run
# over seeds under both executives with `pabt batch`, summarised with `pabt summarize` and per
# family (family_table.sh). bench/README.md, "The population benchmark", has the figures.
#
#   bench/population/run.sh [SCENE_SEEDS [RUN_SEEDS [OUT]]]
#   bench/population/run.sh 1..20 1..5 out/population     # 200 scenes x 5 seeds x 2 = 2000 runs
#   bench/population/run.sh 1..20 1 out/population        # run seed 1 only; then 2..5 adds to it
#
# Results go to OUT/results_RUNSEEDS.jsonl, one file per call (the scenes are the same files
# on every call: a scene is a function of its family and seed); the summaries cover every
# results file in OUT.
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
results="$OUT/results_$RUNS.jsonl"
# Exit 1 when some run missed its expected outcome: that is a result, not a failure here.
rc=0
"$PABT" batch "$OUT/scenes" --seeds "$RUNS" --executive both -j "$JOBS" -q -o "$results" || rc=$?
[ "$rc" -le 1 ] || exit "$rc"
end=$(date +%s)
echo "seeds $RUNS: $(wc -l < "$results") runs, $((end - start)) s wall, -j $JOBS" | tee -a "$OUT/wall.txt"

"$PABT" summarize "$OUT"/results_*.jsonl --markdown > "$OUT/summary.md"
"$here/family_table.sh" "$OUT"/results_*.jsonl > "$OUT/families.md"
cat "$OUT/families.md"
