#!/usr/bin/env bash
# The same solve with 1 and 2 threads: a budget of backups gives the same bounds for any thread
# count, so the 2 / 1 ratio of the solve's time is what the second core buys on that work. The
# runs alternate (1, 2, 1, 2, ...) and the best of each is kept; the bounds of every run are
# checked equal. Prints a markdown table.
#   bench/run_pomdp_same_work.sh [REPETITIONS=3] [FILE:BACKUPS...]
# (FILE: a path, or a name among the shared benchmark files; default Tiger-grid 15,000,
# Hallway2 4,000 and RockSample[7,8] 3,000.)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
reps=${1:-3}
shift || true
(($# > 0)) || set -- nova_tiger_grid.pomdp:15000 sarsop_Hallway2.pomdp:4000 RockSample_7_8.pomdp:3000
source "$root/bench/pomdp_common.sh"  # pomdp_files_dir
bin="$root/build/aspectlab"
[[ -x $bin ]] || { echo "build aspectlab first: cmake --build build" >&2; exit 2; }
echo "| problem | backups | 1 thread | 2 threads | 2 / 1 | bounds at the end (every run) |"
echo "|---|---:|---:|---:|---:|---|"
for spec in "$@"; do
  f=${spec%:*} backups=${spec##*:}
  [[ -e $f ]] || f="$(pomdp_files_dir)/$f"
  best1=1e9 best2=1e9 bounds=""
  for ((r = 0; r < reps; r++)); do
    for t in 1 2; do
      read -r s lower upper vectors <<< "$("$bin" solve "$f" --backups "$backups" --threads "$t" --json 2>/dev/null |
        python3 -c 'import json,sys; j=json.load(sys.stdin); print(j["time_s"], "%.4f" % j["lower"], "%.4f" % j["upper"], j["alpha_vectors"])')"
      here="$lower / $upper, $vectors vectors"
      [[ -z $bounds || $bounds == "$here" ]] || { echo "$(basename "$f"): bounds differ: $bounds and $here" >&2; exit 1; }
      bounds=$here
      if [[ $t == 1 ]]; then best1=$(python3 -c "print(min($best1, $s))"); else best2=$(python3 -c "print(min($best2, $s))"); fi
    done
  done
  printf '| %s | %s | %.2f s | %.2f s | %.2f | %s |\n' "$(basename "$f")" "$backups" "$best1" "$best2" \
    "$(python3 -c "print($best2 / $best1)")" "$bounds"
done
