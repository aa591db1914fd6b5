#!/usr/bin/env bash
# Does a search give the same record twice on this GPU? For each mode of MODES (default: all
# four) runs a small TD run of experiment 2 (CPU-sized config, 7 trials, ACTIONS actions)
# twice and compares the two runs' trials.csv: "default", XLA's defaults and
# belief.saliency_sum = "scatter"; "deterministic", the scatter with
# XLA_FLAGS=--xla_gpu_deterministic_ops=true; "matmul", XLA's defaults with
# belief.saliency_sum = "matmul"; "auto", XLA's defaults with the default
# belief.saliency_sum = "auto" (the product on a GPU, the scatter on a CPU). The first two
# modes also run bench/scatter_determinism.py (the saliency-to-cell sums, R times on the same
# inputs).
# COMPILES=shared (the default) lets the second run load the first run's compiled programs
# from the compile cache, so the two runs execute the same kernels; COMPILES=separate gives
# each run a cache of its own, so each compiles (and autotunes) afresh. XLA_FLAGS from the
# environment goes to every run (XLA_FLAGS=--xla_gpu_autotune_level=0: no autotuning).
# Everything lands in $OUT/determinism/ (tables, logs, the run folders' trials.csv).
#   OUT=/tmp/out bash bench/gpu_determinism.sh
#   MODES=auto COMPILES=separate OUT=/tmp/out bash bench/gpu_determinism.sh
set -uo pipefail
OUT=${OUT:-runs/gpu/out}
ACTIONS=${ACTIONS:-60}
MODES=${MODES:-default deterministic matmul auto}
COMPILES=${COMPILES:-shared}
# shellcheck source=bench/lib.sh
source "$(dirname "$0")/lib.sh"
require_positive_ints gpu_determinism.sh ACTIONS
for mode in $MODES; do
  case $mode in
    default | deterministic | matmul | auto) ;;
    *)
      echo "gpu_determinism.sh: MODES holds '$mode': allowed default, deterministic, matmul, auto" >&2
      exit 2
      ;;
  esac
done
if [[ $COMPILES != shared && $COMPILES != separate ]]; then
  echo "gpu_determinism.sh: COMPILES = '$COMPILES': allowed shared, separate" >&2
  exit 2
fi
dest="$OUT/determinism"
mkdir -p "$dest"
work=$(mktemp -d)
nvidia-smi --query-gpu=name --format=csv,noheader > "$dest/card.txt" 2>&1
for mode in $MODES; do
  flags=${XLA_FLAGS:-}
  sum=scatter
  if [[ $mode == deterministic ]]; then flags="$flags --xla_gpu_deterministic_ops=true"; fi
  if [[ $mode == matmul || $mode == auto ]]; then sum=$mode; fi
  if [[ $mode == default || $mode == deterministic ]]; then
    XLA_FLAGS="$flags" python bench/scatter_determinism.py --worlds 1 35 256 --repeats 20 \
      > "$dest/scatter_$mode.md" 2> "$dest/scatter_$mode.log"
  fi
  for run in a b; do
    start=$(date +%s)
    cache="$work/cache_$mode"
    if [[ $COMPILES == separate ]]; then cache="$work/cache_$mode-$run"; fi
    XLA_FLAGS="$flags" AVS_JAX_COMPILE_CACHE="$cache" python -m avs_jax run \
      configs/exp2_disaster_cpu.toml --set 'trials.methods=["TD"]' --set trials.seeds=1 \
      --set trials.max_actions="$ACTIONS" --set belief.saliency_sum="$sum" \
      --out "$work/$mode-$run" --quiet \
      > "$dest/run_$mode-$run.log" 2>&1
    echo "$mode-$run: rc $?, $(( $(date +%s) - start )) s (compiles $COMPILES)" >> "$dest/runs.txt"
    cp "$work/$mode-$run/trials.csv" "$dest/trials_$mode-$run.csv" 2>/dev/null
  done
  if cmp -s "$dest/trials_$mode-a.csv" "$dest/trials_$mode-b.csv"; then
    echo "$mode: the two runs' trials.csv are identical" >> "$dest/runs.txt"
  else
    echo "$mode: the two runs' trials.csv differ" >> "$dest/runs.txt"
  fi
done
cat "$dest/card.txt" "$dest"/scatter_*.md "$dest/runs.txt"
rm -rf "$work"
