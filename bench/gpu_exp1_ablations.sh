#!/usr/bin/env bash
# The ablations of our resolved ambiguities at experiment 1's full size on one GPU, one after
# another, each a run of its own by bench/gpu_exp1_shards.sh (start headings drawn, as
# results/exp1_gpu_turn180_seeds40) in $ROOT/exp1_abl_<name>, with one switch:
#   nocutoff   sensor.range_cutoff = false
#   occlusion  belief.occlusion_aware = planner.occlusion_aware = true
#   geodesic   planner.heuristic_distance = "geodesic"
#   peak1      sensor.angle_peak_one = true
# ABLATIONS (default all four, in that order) names those to run. On from where the run
# folders stand, as bench/gpu_exp1_seeds.sh goes through pairs of seeds: a run holding all its
# chunks is skipped, one begun is resumed, one not begun is begun, until BUDGET_S seconds have
# passed; none is begun with less than MIN_S seconds left, nor after one still unfinished when
# its run stops. Each run of this call packs into $OUT/<name>/ (bench/gpu_unpack.sh joins it).
# METHODS (default '["TD"]'), SEEDS (default 4) from FIRST_SEED (default 0), P processes
# (default 2) of CHUNK_SIZE worlds (default 54); a run's chunks: methods x ceil(27 SEEDS /
# CHUNK_SIZE), one method a chunk. Methods other than TD alone name their folders too, so
# that each method list has runs of its own: METHODS='["NOSAL","BU+TD"]' runs nocutoff in
# $ROOT/exp1_abl_nocutoff_nosal_butd and packs it into $OUT/nocutoff_nosal_butd/. Each
# pairs trial by trial with the 40-seed run:
#   BUDGET_S=560 OUT=$OUT bash bench/gpu_exp1_ablations.sh
#   avs-jax compare runs/gpu/exp1_abl_nocutoff --against results/exp1_gpu_turn180_seeds40
set -uo pipefail
ROOT=${ROOT:-runs/gpu}
OUT=${OUT:-runs/gpu/out}
BUDGET_S=${BUDGET_S:-560}
MIN_S=${MIN_S:-60}
KNOWN_ABLATIONS="nocutoff occlusion geodesic peak1"
ABLATIONS=${ABLATIONS:-$KNOWN_ABLATIONS}
METHODS=${METHODS:-'["TD"]'}
SEEDS=${SEEDS:-4}
FIRST_SEED=${FIRST_SEED:-0}
CHUNK_SIZE=${CHUNK_SIZE:-54}
P=${P:-2}
export P METHODS
# shellcheck source=bench/lib.sh
source "$(dirname "$0")/lib.sh"
require_positive_ints gpu_exp1_ablations.sh BUDGET_S MIN_S SEEDS CHUNK_SIZE P
if [[ ! "$FIRST_SEED" =~ ^[0-9]+$ ]]; then
  echo "gpu_exp1_ablations.sh: FIRST_SEED = '$FIRST_SEED': must be a whole number" >&2
  exit 2
fi
switches() {
  case $1 in
    nocutoff) echo "--set sensor.range_cutoff=false" ;;
    occlusion) echo "--set belief.occlusion_aware=true --set planner.occlusion_aware=true" ;;
    geodesic) echo '--set planner.heuristic_distance="geodesic"' ;;
    peak1) echo "--set sensor.angle_peak_one=true" ;;
    *) return 1 ;;
  esac
}
for name in $ABLATIONS; do
  if ! switches "$name" > /dev/null; then
    echo "gpu_exp1_ablations.sh: ABLATIONS holds '$name': each must be one of" \
      "${KNOWN_ABLATIONS// /, }" >&2
    exit 2
  fi
done
# The methods' count, and the folder suffix of a method list other than TD's ("_nosal_butd").
if ! parsed=$(python3 -c 'import json, re, sys; m = json.loads(sys.argv[1]); assert isinstance(m, list) and m and all(isinstance(x, str) for x in m); print(len(m), "" if m == ["TD"] else "".join("_" + re.sub("[^a-z0-9]", "", x.lower()) for x in m))' "$METHODS" 2> /dev/null); then
  echo "gpu_exp1_ablations.sh: METHODS = '$METHODS': must be a JSON list of method names," \
    "e.g. '[\"TD\"]'" >&2
  exit 2
fi
read -r methods suffix <<< "$parsed"
CHUNKS=$(( methods * ((27 * 10#$SEEDS + 10#$CHUNK_SIZE - 1) / 10#$CHUNK_SIZE) ))
started=$(date +%s)
for name in $ABLATIONS; do
  # shellcheck disable=SC2046  # the switches are words to split
  run_in_turn gpu_exp1_ablations.sh "$name$suffix" "$ROOT/exp1_abl_$name$suffix" \
    env SEEDS="$SEEDS" OUT="$OUT/$name$suffix" bash "$(dirname "$0")/gpu_exp1_shards.sh" \
    --set trials.first_seed="$FIRST_SEED" --set trials.start_turn_deg=180 \
    --set trials.chunk_size="$CHUNK_SIZE" $(switches "$name") || break
done
