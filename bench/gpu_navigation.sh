#!/usr/bin/env bash
# The navigation measurements on a GPU: the step profile at 256 worlds, and experiment 1 at the
# paper's action budget (300) for NOSAL and TD. Resumable: runs go to runs/gpu/ and each call
# packs what has finished (every finished chunk) into $OUT/exp1_run.tar.gz; unpack it into
# runs/gpu/ and carry runs/gpu to the next call, which resumes.
#   bash bench/gpu_navigation.sh step|exp1|both   (OUT defaults to runs/gpu/out)
set -uo pipefail
OUT=${OUT:-runs/gpu/out}
mkdir -p runs/gpu "$OUT"
nvidia-smi --query-gpu=name --format=csv,noheader | tee "$OUT/card.txt"
what=${1:-both}
if [ "$what" = step ] || [ "$what" = both ]; then
  timeout "${STEP_BUDGET_S:-240}" python -m avs_jax bench step configs/exp1_office.toml \
    --method NOSAL --worlds 256 --repeats 3 --cycles 1 2>&1 | tee "$OUT/step_office_256.txt"
fi
if [ "$what" = exp1 ] || [ "$what" = both ]; then
  started=$(date +%s)
  timeout "${BUDGET_S:-300}" python -m avs_jax run configs/exp1_office.toml \
    --set 'trials.methods=["NOSAL","TD"]' --out runs/gpu/exp1 \
    $( [ -f runs/gpu/exp1/config.toml ] && echo --resume ) 2> "$OUT/exp1_progress.txt"
  echo "exp1 exit $? after $(( $(date +%s) - started )) s" | tee -a "$OUT/exp1_progress.txt"
  tar czf "$OUT/exp1_run.tar.gz" -C runs/gpu exp1
fi
