#!/usr/bin/env bash
# What two cores of this machine give at this moment: the same one-thread solve (a budget of
# backups) timed alone, then twice at once. If the copies at once take T_a and T_b against T
# alone, the cores run at T/T_a and T/T_b of one core's speed, and work split perfectly between
# them (each taking the next piece when free) takes at best 1 / (T/T_a + T/T_b) of the time
# alone: the floor under any 2-thread / 1-thread ratio measured then. On a machine whose cores
# are its own that floor is 0.5; a shared host's second core can bring it well above.
#   bench/run_core_ceiling.sh FILE BACKUPS [REPETITIONS=2]
# Prints a markdown row per repetition: | file | repetition | T | T_a, T_b | floor |.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
file=$1 backups=$2 reps=${3:-2}
bin="$root/build/aspectlab"
[[ -x $bin ]] || { echo "build aspectlab first: cmake --build build" >&2; exit 2; }
solve_s() { "$bin" solve "$file" --backups "$backups" --json 2>/dev/null | python3 -c 'import json,sys; print(json.load(sys.stdin)["time_s"])'; }
for ((r = 1; r <= reps; r++)); do
  alone=$(solve_s)
  tmp=$(mktemp)
  solve_s > "$tmp" &
  other=$!
  mine=$(solve_s)
  wait "$other"
  theirs=$(cat "$tmp")
  rm -f "$tmp"
  floor=$(python3 -c "print('%.2f' % (1 / ($alone / $mine + $alone / $theirs)))")
  printf '| %s | %d | %.2f s | %.2f s, %.2f s | %s |\n' "$(basename "$file")" "$r" "$alone" "$mine" "$theirs" "$floor"
done
