#!/usr/bin/env bash
# One thread against two, and HSVI2's observation choice against a sampled one, on the same run:
# for each file every configuration solves in turn (the order alternating between repetitions),
# with the machine otherwise idle, and the table says when each first reached SARSOP's 30 s lower
# bound. Prints a markdown table, then what two cores of this machine gave in each repetition
# (bench/run_core_ceiling.sh, run just before that repetition's solves of the file). Each row also
# says how long a cache line took between the two cores just before that solve (core_latency, a
# round trip in ns): the team's hand-offs cost that, and on a VM it moves with the host.
#   bench/run_pomdp_threads.sh [SECONDS=20] [REPETITIONS=2] [FILE...]
# (FILE: a path, or a name among the shared benchmark files; default Tiger-grid, Hallway2 and
# RockSample[7,8], the files issue 16 names; ALGORITHMS="hsvi2-mixed" races that one only.)
# Last, for each file and algorithm, the two-thread time over the one-thread time of each
# repetition, their median, and how many were at 0.6 or less (issue 16's bar).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds=${1:-20} reps=${2:-2}
shift 2 || shift $#
(($# > 0)) || set -- nova_tiger_grid.pomdp sarsop_Hallway2.pomdp RockSample_7_8.pomdp
source "$root/bench/pomdp_common.sh"  # pomdp_files_dir, $sarsop and race_of
bench="$root/build/pomdp_bench"
[[ -x $bench ]] || { echo "build pomdp_bench first: cmake --build build --target pomdp_bench" >&2; exit 2; }
latency="$root/build/core_latency"
[[ -x $latency ]] || { echo "build core_latency first: cmake --build build --target core_latency" >&2; exit 2; }
configs=()
for a in ${ALGORITHMS:-hsvi2-mixed hsvi2-sampled}; do configs+=("$a 1" "$a 2"); done
echo "| problem | algorithm | threads | run | 10 s | ${seconds} s | alpha | peak MiB | SARSOP's 30 s lower reached | core round trip |"
echo "|---|---|---|---|---|---|---|---|---|---|"
ceilings=""
rows=$(mktemp)
trap 'rm -f "$rows"' EXIT
for f in "$@"; do
  [[ -e $f ]] || f="$(pomdp_files_dir)/$f"
  race=$(race_of "$(basename "$f")" | cut -d, -f1)  # the 30 s figure
  for ((r = 1; r <= reps; r++)); do
    # about two seconds of one-thread work on each of the default files
    case $(basename "$f") in nova_tiger_grid.pomdp) budget=6000 ;; *) budget=3000 ;; esac
    ceilings+="$("$root/bench/run_core_ceiling.sh" "$f" "$budget" 1 | sed "s/| 1 |/| $r |/")"$'\n'
    order=("${configs[@]}")
    if ((r % 2 == 0)); then  # the other way round
      order=()
      for ((i = ${#configs[@]} - 1; i >= 0; i--)); do order+=("${configs[i]}"); done
    fi
    for c in "${order[@]}"; do
      read -r algorithm threads <<< "$c"
      trip=$("$latency" 3)
      row=$("$bench" "$f" --seconds "$seconds" --checkpoints "10,$seconds" --algorithm "$algorithm" \
              --threads "$threads" ${race:+--race "$race"} 2>/dev/null)
      # pomdp_bench's row: | problem | S | A | O | load s | to gap | checkpoints... | alpha | MiB | race |
      awk -F'|' -v a="$algorithm" -v t="$threads" -v r="$r" -v trip="$trip" \
        '{ printf "|%s| %s | %s | %s |", $2, a, t, r; for (i = 8; i < NF; i++) printf "%s|", $i; printf " %s ns |\n", trip }' <<< "$row" | tee -a "$rows"
    done
    echo "  done $(basename "$f"), run $r" >&2
  done
done
echo
echo "| problem | run | one-thread solve alone | two at once | floor under 2 / 1 threads |"
echo "|---|---|---|---|---|"
printf '%s' "$ceilings"
echo
echo "| problem | algorithm | 2 threads / 1, each repetition | median | at 0.6 or less |"
echo "|---|---|---|---|---|"
python3 - "$rows" <<'PY'
import re, statistics, sys
times = {}  # (problem, algorithm) -> {repetition: {threads: seconds to the race's bound}}
for line in open(sys.argv[1]):
    cells = [c.strip() for c in line.split("|")]
    reached = re.search(r":\s*([\d.]+) s", cells[9])  # "2.1278 (30 s): 4.47 s"
    if reached:
        times.setdefault((cells[1], cells[2]), {}).setdefault(cells[4], {})[cells[3]] = float(reached.group(1))
for (problem, algorithm), by_run in times.items():
    ratios = [t["2"] / t["1"] for _, t in sorted(by_run.items()) if "1" in t and "2" in t]
    if ratios:
        print(f"| {problem} | {algorithm} | {', '.join(f'{x:.3f}' for x in ratios)} | "
              f"{statistics.median(ratios):.3f} | {sum(x <= 0.6 for x in ratios)} of {len(ratios)} |")
PY
