#!/usr/bin/env bash
# Experiment 1 at full size (paper camera and planner, 300 actions) on one GPU, as P processes
# running side by side, each a shard of the run (`--process-index K --process-count P`), so
# that the card works on several chunks of 27 worlds at once (one process against four was
# not measured). Resumable: the run folder is $RUN
# (default runs/gpu/exp1_seeds2); every call packs it, with every finished chunk, into
# $OUT/exp1_shards.tar.gz. Unpack that into runs/gpu/ and carry runs/gpu to go on elsewhere.
#   P=4 BUDGET_S=500 bash bench/gpu_exp1_shards.sh   (then: avs-jax report $RUN)
# P processes, SEEDS seeds, WORKERS AIM host threads per process (4: a 16-core host, P = 4).
set -uo pipefail
OUT=${OUT:-runs/gpu/out}
RUN=${RUN:-runs/gpu/exp1_seeds2}
P=${P:-4}
SEEDS=${SEEDS:-2}
METHODS=${METHODS:-'["NOSAL","TD","BU+TD","BU","BU+BU*TD","PRIOR"]'}
# attention.workers is part of the run's config, so it is fixed here rather than derived from
# this host's cores: a run resumed on a host with another core count keeps the same config.
WORKERS=${WORKERS:-4}
for name in P SEEDS WORKERS; do
  value=${!name}
  if [[ ! "$value" =~ ^[0-9]+$ ]] || (( 10#$value < 1 )); then
    echo "gpu_exp1_shards.sh: $name = '$value': must be an integer >= 1" >&2
    exit 2
  fi
done
mkdir -p "$RUN" "$OUT"
nvidia-smi --query-gpu=name --format=csv,noheader | tee "$OUT/card.txt"
# Each process takes a share of the card's memory.
XLA_PYTHON_CLIENT_MEM_FRACTION=$(python3 -c "print(round(0.9 / $P, 3))")
export XLA_PYTHON_CLIENT_MEM_FRACTION PYTHONUNBUFFERED=1
export AVS_JAX_COMPILE_CACHE=${AVS_JAX_COMPILE_CACHE:-$PWD/runs/gpu/cache}
started=$(date +%s)
for k in $(seq 0 $((P - 1))); do
  resume=; [ -f "$RUN/shard-$k-of-$P/config.toml" ] && resume=--resume
  timeout "${BUDGET_S:-500}" python -m avs_jax run configs/exp1_office.toml \
    --set trials.seeds="$SEEDS" --set "trials.methods=$METHODS" \
    --set attention.workers="$WORKERS" --out "$RUN" --process-index "$k" \
    --process-count "$P" $resume --quiet > "$OUT/shard$k.log" 2>&1 &
done
wait
echo "shards stopped after $(( $(date +%s) - started )) s" | tee -a "$OUT/shards.txt"
for k in $(seq 0 $((P - 1))); do
  echo "shard $k: $(ls "$RUN/shard-$k-of-$P/chunks" 2>/dev/null | grep -c '^chunk_') chunks" \
    | tee -a "$OUT/shards.txt"
done
tar czf "$OUT/exp1_shards.tar.gz" -C "$(dirname "$RUN")" "$(basename "$RUN")"
