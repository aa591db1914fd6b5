# Shared helpers of the bench/*.sh scripts (sourced, not run).

# require_positive_ints SCRIPT NAME...: each named variable must hold an integer >= 1, or the
# calling script exits 2 with a message naming SCRIPT, the variable and its value.
require_positive_ints() {
  local script=$1 name value
  shift
  for name in "$@"; do
    value=${!name}
    if [[ ! "$value" =~ ^[0-9]+$ ]] || (( 10#$value < 1 )); then
      echo "$script: $name = '$value': must be an integer >= 1" >&2
      exit 2
    fi
  done
}

# require_config_file SCRIPT: $CONFIG must name a file, or the calling script exits 2 with a
# message naming SCRIPT and the value.
require_config_file() {
  if [ ! -f "$CONFIG" ]; then
    echo "$1: CONFIG = '$CONFIG': no such file" >&2
    exit 2
  fi
}

# finished_chunks RUN: how many chunk files a run folder holds, of one process or of shards.
finished_chunks() {
  find "$1" -path '*/chunks/chunk_*.csv' 2>/dev/null | wc -l
}

# require_same_process_count SCRIPT RUN: a RUN begun with another process count than $P (its
# shard-K-of-N folders, or a config of its own for one process) makes the calling script exit 2
# with a message naming SCRIPT, P and the count RUN was begun with: shard folders of another P
# would run its chunks again. A RUN not begun passes.
require_same_process_count() {
  local script=$1 run=$2 begun
  begun=$(find "$run" -maxdepth 1 -name 'shard-*-of-*' 2>/dev/null | sed 's/.*-of-//' | sort -u)
  [ -z "$begun" ] && [ -f "$run/config.toml" ] && begun=1  # one process writes $run itself
  if [ -n "$begun" ] && [ "$begun" != "$P" ]; then
    echo "$script: P = $P, but $run was begun with P = $(echo $begun): resume it" \
      "with that P (shard folders of another P would run its chunks again)" >&2
    exit 2
  fi
}

# run_in_turn SCRIPT LABEL RUN COMMAND...: one run of a queue that a call goes through within
# $BUDGET_S seconds of $started (the epoch second the call began): a RUN holding its $CHUNKS
# chunks is skipped (status 0); with less than $MIN_S seconds left none is begun (status 1);
# a RUN begun with another $P is refused (require_same_process_count); else COMMAND runs with
# RUN and BUDGET_S (the seconds left) in its environment, and the status is 1 where RUN still
# lacks chunks after it (stop the queue there), 0 where it is finished. LABEL names RUN in
# the lines printed.
run_in_turn() {
  local script=$1 label=$2 run=$3 left done_now
  shift 3
  (( $(finished_chunks "$run") >= CHUNKS )) && { echo "$label: finished"; return 0; }
  left=$(( BUDGET_S - ($(date +%s) - started) ))
  if (( left < MIN_S )); then
    echo "$label: not begun, ${left} s left (MIN_S = $MIN_S)"
    return 1
  fi
  require_same_process_count "$script" "$run"
  echo "$label: running, ${left} s left"
  RUN=$run BUDGET_S=$left "$@"
  done_now=$(finished_chunks "$run")
  if (( done_now < CHUNKS )); then
    echo "$label: $done_now of $CHUNKS chunks after this call; stopping"
    return 1
  fi
}

# pack_run RUN OUT: RUN (a run or sweep folder) with its finished chunks into
# OUT/<basename of RUN>.tar.gz, and the checkpoints of the chunks in flight apart into
# OUT/<basename>.checkpoints.tar.part00, part01, ... of at most 15 MiB each (none where no
# chunk is in flight): the finished chunks come back even where a machine's limit on the size
# of a returned file keeps the checkpoints there. bench/gpu_unpack.sh joins them again.
pack_run() {
  local run=$1 out=$2 name
  name=$(basename "$run")
  tar czf "$out/$name.tar.gz" --exclude='*.state.npz' -C "$(dirname "$run")" "$name"
  rm -f "$out/$name".checkpoints.tar.part*
  if [ -n "$(find "$run" -name '*.state.npz' -print -quit)" ]; then
    (cd "$(dirname "$run")" && find "$name" -name '*.state.npz' -print0 \
      | tar cf - --null -T - | split -b 15M -d - "$out/$name.checkpoints.tar.part")
  fi
}
