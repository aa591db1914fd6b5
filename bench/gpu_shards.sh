#!/usr/bin/env bash
# Any experiment config on one GPU as P processes side by side, each a shard of one run
# (`--process-index K --process-count P`), so that one process's host work (AIM) may overlap
# another's GPU work. P defaults to 1: on an H200, four processes of experiment 2 (chunks of
# 35 worlds) finished no chunk in 541 s, while one process alone ran its NOSAL chunk in 128 s,
# compile included (bench/README.md); prefer one process with large chunks
# (trials.chunk_size). Resumable: the run folder is $RUN; a shard folder (the run folder itself
# for P = 1) that already holds a config is resumed (`--resume`). Every call packs
# $RUN with every finished chunk into $OUT/<basename of RUN>.tar.gz, and the checkpoint of
# each chunk in flight (saved every 60 s by avs-jax run, so a shard killed at BUDGET_S goes
# on from there) apart into $OUT/<basename of RUN>.checkpoints.tar.part00, part01, ... (PACK=0:
# no packing, for a caller that packs). Unpack both into the folder above $RUN
# (`cat NAME.checkpoints.tar.part* | tar xf -`; no parts where no chunk was in flight) and
# carry it to go on elsewhere. The card's name and each shard's count of finished and
# checkpointed chunks go to $OUT/shards.txt, and with packing each shard's log too (without:
# $OUT/shard<K>.log). Arguments after the script go to `avs-jax run` (the same ones on every
# call, or --resume refuses the changed config):
#   CONFIG=configs/exp2_disaster.toml RUN=runs/gpu/exp2_seeds20 BUDGET_S=540 \
#     bash bench/gpu_shards.sh --set trials.seeds=20 --set trials.chunk_size=70
# then: avs-jax report $RUN. WORKERS is attention.workers (AIM host threads per process),
# part of the run's config and so fixed here (default 4), not derived from this host's cores:
# a run resumed on a host with another core count keeps the same config.
set -uo pipefail
CONFIG=${CONFIG:?"gpu_shards.sh: set CONFIG to an experiment config, e.g. configs/exp2_disaster.toml"}
RUN=${RUN:?"gpu_shards.sh: set RUN to the run folder, e.g. runs/gpu/exp2_seeds20"}
OUT=${OUT:-runs/gpu/out}
P=${P:-1}
WORKERS=${WORKERS:-4}
BUDGET_S=${BUDGET_S:-500}
PACK=${PACK:-1}
# shellcheck source=bench/lib.sh
source "$(dirname "$0")/lib.sh"
require_positive_ints gpu_shards.sh P WORKERS BUDGET_S
if [[ "$PACK" != 0 && "$PACK" != 1 ]]; then
  echo "gpu_shards.sh: PACK = '$PACK': must be 0 (no packing) or 1 (pack, the default)" >&2
  exit 2
fi
require_config_file gpu_shards.sh
mkdir -p "$RUN" "$OUT"
OUT=$(cd "$OUT" && pwd)
nvidia-smi --query-gpu=name --format=csv,noheader | sed 's/^/card: /' | tee -a "$OUT/shards.txt"
# Each process takes a share of the card's memory.
XLA_PYTHON_CLIENT_MEM_FRACTION=$(python3 -c "print(round(0.9 / $P, 3))")
export XLA_PYTHON_CLIENT_MEM_FRACTION PYTHONUNBUFFERED=1
export AVS_JAX_COMPILE_CACHE=${AVS_JAX_COMPILE_CACHE:-$(dirname "$RUN")/cache}
started=$(date +%s)
# A run of one process is written to $RUN itself, a shard K of P to $RUN/shard-K-of-P.
shard_folder() { if (( P == 1 )); then echo "$RUN"; else echo "$RUN/shard-$1-of-$P"; fi; }
for k in $(seq 0 $((P - 1))); do
  resume=; [ -f "$(shard_folder "$k")/config.toml" ] && resume=--resume
  timeout "$BUDGET_S" python -m avs_jax run "$CONFIG" "$@" \
    --set attention.workers="$WORKERS" --out "$RUN" --process-index "$k" \
    --process-count "$P" $resume --quiet > "$OUT/shard$k.log" 2>&1 &
done
wait
echo "shards stopped after $(( $(date +%s) - started )) s" | tee -a "$OUT/shards.txt"
for k in $(seq 0 $((P - 1))); do
  chunks=$(ls "$(shard_folder "$k")/chunks" 2>/dev/null)
  echo "shard $k: $(grep -c '^chunk_[0-9]*\.csv$' <<< "$chunks") chunks finished," \
    "$(grep -c '\.state\.npz$' <<< "$chunks") checkpointed" | tee -a "$OUT/shards.txt"
done
if (( PACK == 1 )); then
  # Each shard's log goes into shards.txt, so that a call returns three kinds of file
  # (shards.txt, the run's tar file, the checkpoints' parts) however many shards ran: a
  # machine that returns a limited number of files drops the extra ones.
  for k in $(seq 0 $((P - 1))); do
    { echo "== shard $k log"; cat "$OUT/shard$k.log"; } >> "$OUT/shards.txt" && rm -f "$OUT/shard$k.log"
  done
  pack_run "$RUN" "$OUT"
fi
