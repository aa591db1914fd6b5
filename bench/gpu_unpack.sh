#!/usr/bin/env bash
# Unpacks what GPU calls brought back into ROOT (default runs/gpu): each folder given holds
# what bench/gpu_shards.sh packed (directly, or one level down as bench/gpu_exp1_seeds.sh's
# $OUT/s<A>/): NAME.tar.gz (the run folder NAME with its finished chunks) and, where chunks
# were in flight, NAME.checkpoints.tar.part00, part01, ... (their checkpoints). Folders are
# taken in the order given, so give the calls' folders oldest first: a run's later pack
# replaces its earlier files, and since a pack's checkpoints are those of the chunks in flight
# when it was made, the run's checkpoints already in ROOT are removed before its pack is
# unpacked (a chunk finished since then has its file instead). Then prints, per run
# unpacked, its finished and checkpointed chunks:
#   bash bench/gpu_unpack.sh /work/.device/1 /work/.device/2
#   # runs/gpu/exp1_turn_s14_15: 12 chunks finished, 0 checkpointed
# A pack of bench/gpu_methods.sh ($OUT/<prefix>methods.tar.gz) holds several run folders and
# their logs: each folder at its top is taken as NAME is above, and those with chunks are
# printed.
# To commit a run without its checkpoints:
#   mkdir -p results/X && tar cf - -C runs/gpu/NAME --exclude='*.state.npz' . | tar xf - -C results/X
set -uo pipefail
ROOT=${ROOT:-runs/gpu}
# shellcheck source=bench/lib.sh
source "$(dirname "$0")/lib.sh"
if (( $# == 0 )); then
  echo "gpu_unpack.sh: give the folders the GPU calls returned, oldest first" >&2
  exit 2
fi
packs=()
for dir in "$@"; do
  if [ ! -d "$dir" ]; then
    echo "gpu_unpack.sh: '$dir' is not a folder" >&2
    exit 2
  fi
  found=$(find "$dir" -maxdepth 2 -name '*.tar.gz' | sort)
  if [ -z "$found" ]; then
    echo "gpu_unpack.sh: '$dir' holds no NAME.tar.gz (nor does any folder in it)" >&2
    exit 2
  fi
  while IFS= read -r pack; do packs+=("$pack"); done <<< "$found"
done
mkdir -p "$ROOT"
unpacked=()
for pack in "${packs[@]}"; do
  name=$(basename "$pack" .tar.gz)
  tops=$(tar tzf "$pack" | sed 's#^\./##' | cut -d/ -f1 | sed '/^$/d' | sort -u) \
    || { echo "gpu_unpack.sh: cannot read $pack" >&2; exit 1; }
  while IFS= read -r top; do
    [ -n "$top" ] && [ -d "$ROOT/$top" ] && find "$ROOT/$top" -name '*.state.npz' -delete
  done <<< "$tops"
  tar xzf "$pack" -C "$ROOT" || { echo "gpu_unpack.sh: cannot unpack $pack" >&2; exit 1; }
  parts=$(find "$(dirname "$pack")" -maxdepth 1 -name "$name.checkpoints.tar.part*" | sort)
  if [ -n "$parts" ]; then
    # shellcheck disable=SC2086  # the part names have no spaces: NAME is a run folder's
    cat $parts | tar xf - -C "$ROOT" || { echo "gpu_unpack.sh: cannot join $name's parts" >&2; exit 1; }
  fi
  while IFS= read -r top; do
    [[ -z "$top" || " ${unpacked[*]} " == *" $top "* ]] || unpacked+=("$top")
  done <<< "$tops"
done
for name in "${unpacked[@]}"; do
  run="$ROOT/$name"
  # a folder of logs (gpu_methods.sh's <prefix>logs) holds no run
  [ -n "$(find "$run" -maxdepth 2 \( -name chunks -o -name config.toml \) -print -quit)" ] || continue
  echo "$run: $(finished_chunks "$run") chunks finished," \
    "$(find "$run" -name '*.state.npz' | wc -l) checkpointed"
done
