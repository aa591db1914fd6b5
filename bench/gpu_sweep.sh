#!/usr/bin/env bash
# One `avs-jax sweep` on one GPU within one call's time, resumable across calls: the horizon
# study at full size, for one. The sweep folder is $RUN; one that holds anything already is
# resumed (`--resume`: finished variants only rewrite their tables, a variant cut off goes on
# from its finished chunks and its checkpoint, saved every 60 s). The sweep is stopped at
# BUDGET_S seconds (default 540), and the call packs $RUN as bench/gpu_shards.sh packs a run
# (lib.sh's pack_run: $OUT/<basename of RUN>.tar.gz and the checkpoints apart in parts);
# $OUT/sweep.txt gets the card, the wall time, each variant's finished and checkpointed
# chunks and the sweep's log. Unpack with bench/gpu_unpack.sh into the folder above $RUN and
# carry it to go on elsewhere. WORKERS is attention.workers (AIM host threads), part of
# every variant's config and so fixed here (default 4), as in gpu_shards.sh. Arguments after
# the script go to `avs-jax sweep` (the same ones on every call):
#   CONFIG=configs/exp0_horizon.toml RUN=runs/gpu/exp0_horizon BUDGET_S=540 OUT=$OUT \
#     bash bench/gpu_sweep.sh --set 'trials.methods=["TD"]'
set -uo pipefail
CONFIG=${CONFIG:?"gpu_sweep.sh: set CONFIG to a config with a [sweep], e.g. configs/exp0_horizon.toml"}
RUN=${RUN:?"gpu_sweep.sh: set RUN to the sweep folder, e.g. runs/gpu/exp0_horizon"}
OUT=${OUT:-runs/gpu/out}
WORKERS=${WORKERS:-4}
BUDGET_S=${BUDGET_S:-540}
# shellcheck source=bench/lib.sh
source "$(dirname "$0")/lib.sh"
require_positive_ints gpu_sweep.sh WORKERS BUDGET_S
require_config_file gpu_sweep.sh
resume=
[ -d "$RUN" ] && [ -n "$(ls -A "$RUN")" ] && resume=--resume
mkdir -p "$RUN" "$OUT"
OUT=$(cd "$OUT" && pwd)
nvidia-smi --query-gpu=name --format=csv,noheader | sed 's/^/card: /' | tee -a "$OUT/sweep.txt"
export PYTHONUNBUFFERED=1
export AVS_JAX_COMPILE_CACHE=${AVS_JAX_COMPILE_CACHE:-$(dirname "$RUN")/cache}
started=$(date +%s)
timeout "$BUDGET_S" python -m avs_jax sweep "$CONFIG" "$@" --set attention.workers="$WORKERS" \
  --out "$RUN" $resume --quiet > "$OUT/sweep.log" 2>&1
status=$?
echo "sweep stopped after $(( $(date +%s) - started )) s (exit $status)" | tee -a "$OUT/sweep.txt"
for variant in "$RUN"/*/; do
  [ -d "$variant" ] || continue
  echo "$(basename "$variant"): $(finished_chunks "$variant") chunks finished," \
    "$(find "$variant" -name '*.state.npz' | wc -l) checkpointed" | tee -a "$OUT/sweep.txt"
done
{ echo "== sweep log"; cat "$OUT/sweep.log"; } >> "$OUT/sweep.txt" && rm -f "$OUT/sweep.log"
pack_run "$RUN" "$OUT"
