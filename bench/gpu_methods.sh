#!/usr/bin/env bash
# One experiment config on one GPU, one method after another, each its own run folder
# (one process, bench/gpu_shards.sh with P = 1), within one call's time: DEADLINE_S seconds
# from the start for all of them (default 560). Each method gets what is left, and no method
# starts with less than MIN_S seconds (default 90) left. A method whose run was cut off at the
# deadline resumes on the next call (gpu_shards.sh passes --resume to a folder that holds a
# config); a finished one has no chunk left to run and only writes its trials.csv again. The
# run folders are $RUN_PREFIX<slug>, the method's name with + as p and * as m (BU+BU*TD:
# BUpBUmTD). After each method the call packs every run folder it touched, with each
# method's logs (<basename of RUN_PREFIX>logs/<slug>/: shard0.log, shards.txt with the card),
# into one file, $OUT/<basename of RUN_PREFIX>methods.tar.gz, so that what comes back from
# a call is one file however many methods ran (a packing that fails makes the call exit 1). Unpack it into the folder above RUN_PREFIX to go on or to
# merge: `avs-jax merge` joins the run folders (REPRODUCTION.md). Arguments after the script
# go to `avs-jax run` for every method. Experiment 2's four attention methods, 5 seeds:
#   CONFIG=configs/exp2_disaster.toml RUN_PREFIX=runs/gpu/exp2_s5_ \
#     METHODS="TD BU+TD BU BU+BU*TD" bash bench/gpu_methods.sh \
#     --set trials.seeds=5 --set trials.chunk_size=35
set -uo pipefail
CONFIG=${CONFIG:?"gpu_methods.sh: set CONFIG to an experiment config, e.g. configs/exp2_disaster.toml"}
RUN_PREFIX=${RUN_PREFIX:?"gpu_methods.sh: set RUN_PREFIX, e.g. runs/gpu/exp2_s5_"}
METHODS=${METHODS:?"gpu_methods.sh: set METHODS, e.g. \"TD BU+TD BU BU+BU*TD\""}
OUT=${OUT:-runs/gpu/out}
DEADLINE_S=${DEADLINE_S:-560}
MIN_S=${MIN_S:-90}
# shellcheck source=bench/lib.sh
source "$(dirname "$0")/lib.sh"
require_positive_ints gpu_methods.sh DEADLINE_S MIN_S
started=$(date +%s)
mkdir -p "$OUT" "$(dirname "$RUN_PREFIX")"
# absolute, as tar resolves a relative -C against the -C before it
run_parent=$(cd "$(dirname "$RUN_PREFIX")" && pwd)
logs=$(mktemp -d)
logname="$(basename "$RUN_PREFIX")logs"
packed="$OUT/$(basename "$RUN_PREFIX")methods.tar.gz"
touched=()
pack_failed=0
for method in $METHODS; do
  slug=$(printf '%s' "$method" | tr '+*' 'pm')
  run="$RUN_PREFIX$slug"
  left=$(( DEADLINE_S - ($(date +%s) - started) ))
  if (( left < MIN_S )); then
    echo "$method: not started, $left s left (MIN_S = $MIN_S)"
    continue
  fi
  CONFIG="$CONFIG" RUN="$run" OUT="$logs/$logname/$slug" BUDGET_S="$left" P=1 PACK=0 \
    bash "$(dirname "$0")/gpu_shards.sh" "$@" --set "trials.methods=[\"$method\"]"
  echo "$method: stopped after $(( $(date +%s) - started )) s of the call"
  touched+=("$(basename "$run")")
  if ! tar czf "$packed" -C "$logs" "$logname" -C "$run_parent" "${touched[@]}"; then
    echo "gpu_methods.sh: packing ${touched[*]} into $packed failed" >&2
    pack_failed=1
  fi
done
rm -rf "$logs"
if (( pack_failed )); then exit 1; fi
if (( ${#touched[@]} )); then echo "packed ${touched[*]} into $packed"; fi
