#!/usr/bin/env bash
# Experiment 1 at full size (paper camera and planner, 300 actions) on one GPU, as P processes
# side by side (bench/gpu_shards.sh), SEEDS seeds, the six methods (METHODS). Resumable: the
# run folder is $RUN (default runs/gpu/exp1_seeds2); every call packs it, with every finished
# chunk, into $OUT/<basename of RUN>.tar.gz (exp1_seeds2.tar.gz). Unpack that into runs/gpu/
# and carry runs/gpu to go on elsewhere. Arguments after the script go to `avs-jax run`, e.g.
# independent seeds (REPRODUCTION.md, "Seeds that differ") in a folder of their own:
#   RUN=runs/gpu/exp1_turn_x40 SEEDS=40 bash bench/gpu_exp1_shards.sh --set trials.start_turn_deg=180
#   P=4 BUDGET_S=500 bash bench/gpu_exp1_shards.sh   (then: avs-jax report $RUN)
set -uo pipefail
SEEDS=${SEEDS:-2}
# shellcheck source=bench/lib.sh
source "$(dirname "$0")/lib.sh"
require_positive_ints gpu_exp1_shards.sh SEEDS
METHODS=${METHODS:-'["NOSAL","TD","BU+TD","BU","BU+BU*TD","PRIOR"]'}
# P = 4 processes, as the committed run (results/exp1_gpu_seeds2) was made and resumed.
CONFIG=configs/exp1_office.toml RUN=${RUN:-runs/gpu/exp1_seeds2} P=${P:-4} \
  AVS_JAX_COMPILE_CACHE=${AVS_JAX_COMPILE_CACHE:-$PWD/runs/gpu/cache} \
  exec bash "$(dirname "$0")/gpu_shards.sh" --set trials.seeds="$SEEDS" --set "trials.methods=$METHODS" "$@"
