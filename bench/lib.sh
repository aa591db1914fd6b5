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

# finished_chunks RUN: how many chunk files a run folder holds, of one process or of shards.
finished_chunks() {
  find "$1" -path '*/chunks/chunk_*.csv' 2>/dev/null | wc -l
}
