#!/usr/bin/env bash
# Experiment 1's seeds two at a time on one GPU, each pair a run of its own made by
# bench/gpu_exp1_shards.sh (start headings drawn, $ROOT/exp1_turn_s<A>_<A+1>, P processes),
# on from where those run folders stand: in seed order from FIRST to LAST, a pair whose
# folder holds all its CHUNKS chunks (six methods x two seeds in chunks of 27 worlds: 12) is
# skipped, a pair begun is resumed, a pair not begun is begun, until BUDGET_S seconds have
# passed. No pair is begun with less than MIN_S seconds left, and none after a pair that is
# still unfinished when its run stops (its budget ran out, or it failed). Each pair run in
# this call packs into $OUT/s<A>/ (its tar file, its checkpoints' parts, shards.txt): unpack
# each into $ROOT (`tar xzf`, `cat *.checkpoints.tar.part* | tar xf -`) and call again to go
# on. The seeds of each pair are `--set trials.first_seed=<A>`, so the pairs merge with
# `avs-jax merge` into one run of all the seeds (REPRODUCTION.md, "How to run them"):
#   FIRST=12 LAST=39 BUDGET_S=560 OUT=$OUT bash bench/gpu_exp1_seeds.sh
# P (processes, default 4) goes to gpu_exp1_shards.sh; CHUNK_SIZE, where set, to the runs as
# trials.chunk_size (the config's 27 otherwise), and CHUNKS then defaults to the chunks a pair
# has at that size (6 methods x ceil(54 / CHUNK_SIZE)). A pair must be resumed with the P and
# CHUNK_SIZE it was begun with (--resume refuses a changed config), e.g. fewer processes with
# larger chunks for the next pairs:
#   FIRST=18 LAST=39 P=2 CHUNK_SIZE=54 BUDGET_S=560 OUT=$OUT bash bench/gpu_exp1_seeds.sh
set -uo pipefail
FIRST=${FIRST:-12}
LAST=${LAST:-39}
ROOT=${ROOT:-runs/gpu}
OUT=${OUT:-runs/gpu/out}
BUDGET_S=${BUDGET_S:-560}
MIN_S=${MIN_S:-60}
P=${P:-4}
export P
# shellcheck source=bench/lib.sh
source "$(dirname "$0")/lib.sh"
chunk_args=()
if [ -n "${CHUNK_SIZE:-}" ]; then
  require_positive_ints gpu_exp1_seeds.sh CHUNK_SIZE
  chunk_args=(--set trials.chunk_size="$CHUNK_SIZE")
  CHUNKS=${CHUNKS:-$(( 6 * ((54 + 10#$CHUNK_SIZE - 1) / 10#$CHUNK_SIZE) ))}
fi
CHUNKS=${CHUNKS:-12}
require_positive_ints gpu_exp1_seeds.sh LAST BUDGET_S MIN_S CHUNKS P
if [[ ! "$FIRST" =~ ^[0-9]+$ ]] || (( 10#$LAST < 10#$FIRST + 1 )); then
  echo "gpu_exp1_seeds.sh: FIRST = '$FIRST', LAST = '$LAST': FIRST must be a whole number" \
    "and LAST >= FIRST + 1 (pairs of seeds)" >&2
  exit 2
fi
started=$(date +%s)
for (( a = 10#$FIRST; a + 1 <= 10#$LAST; a += 2 )); do
  run_in_turn gpu_exp1_seeds.sh "seeds $a and $((a + 1))" "$ROOT/exp1_turn_s${a}_$((a + 1))" \
    env SEEDS=2 OUT="$OUT/s$a" bash "$(dirname "$0")/gpu_exp1_shards.sh" \
    --set trials.first_seed="$a" --set trials.start_turn_deg=180 ${chunk_args[@]+"${chunk_args[@]}"} \
    || break
done
