#!/usr/bin/env bash
# The navigation measurements on a GPU: experiment 1 at the paper's action budget (300) for
# NOSAL and TD, and the step profile at 256 worlds. Resumable: runs go to runs/gpu/ (kept on a
# warm machine between calls), and each call copies what has finished to $OUT.
#   bash bench/gpu_navigation.sh exp1|step   (OUT defaults to runs/gpu/out)
set -uo pipefail
OUT=${OUT:-runs/gpu/out}
mkdir -p runs/gpu "$OUT"
case "${1:-exp1}" in
  exp1)
    timeout "${BUDGET_S:-480}" python -m avs_jax run configs/exp1_office.toml \
      --set 'trials.methods=["NOSAL","TD"]' --out runs/gpu/exp1 --quiet \
      $( [ -f runs/gpu/exp1/config.toml ] && echo --resume )
    echo "exit $?"
    cp runs/gpu/exp1/trials.csv "$OUT/exp1_trials.csv" 2>/dev/null
    cp runs/gpu/exp1/config.toml "$OUT/exp1_config.toml" 2>/dev/null
    ;;
  step)
    python -m avs_jax bench step configs/exp1_office.toml --method NOSAL --worlds 256 \
      --repeats 3 --cycles 1 | tee "$OUT/step_office_256.txt"
    ;;
esac
nvidia-smi --query-gpu=name --format=csv,noheader
