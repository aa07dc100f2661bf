#!/usr/bin/env bash
# Runs pomdp_bench on every shared benchmark file and writes bench/results/pomdp-ALGORITHM.md
# with the machine it ran on, next to SARSOP's figures, then RockSample[7,8] alone for
# LONG seconds (its memory after a long run). Usage:
#   bench/run_pomdp_bench.sh [SECONDS=120] [PARALLEL=2] [ALGORITHM=hsvi2-mixed] [LONG=300]
# The binary is copied first, so the tree can be rebuilt while this runs.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds=${1:-120}
parallel=${2:-2}
algorithm=${3:-hsvi2-mixed}
long=${4:-300}
out="$root/bench/results/pomdp-$algorithm.md"
src="${POMDP_BENCH:-$root/build/pomdp_bench}"
[[ -x $src ]] || { echo "build first: ./lab test (or cmake --build build)"; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bin="$tmp/pomdp_bench"
cp "$src" "$bin"
commit=$(git -C "$root" rev-parse --short HEAD)
dirty=$(git -C "$root" status --porcelain --untracked-files=no -- core bench | grep -v "bench/results/" || true)

source "$root/bench/pomdp_common.sh"  # pomdp_files_dir, $sarsop and race_of
files=$(pomdp_files_dir)

run() {  # file, seconds, checkpoints -> one table row
  local f=$1 name race exact
  name=$(basename "$f")
  race=$(race_of "$name")
  local row
  row=$("$bin" "$f" --seconds "$2" --checkpoints "$3" --algorithm "$algorithm" ${race:+--race "$race"} 2>/dev/null || true)
  # Where SARSOP converged, the race is 'to gap' against its time; a refused file's row is one cell.
  if [[ -z $race && $row != *"| refused"* ]]; then
    exact=$(echo "$sarsop" | awk -F'|' -v f="$name" '$1 == f && $4 ~ /exact/ { print $2 }')
    local note=""
    [[ -n $exact ]] && note="SARSOP's gap in $exact s"
    row="$row $note |"
  fi
  echo "$row"
}
export -f run race_of
export bin algorithm sarsop

ls "$files"/*.pomdp "$files"/*.POMDP | sort > "$tmp/list"
echo "solving $(wc -l < "$tmp/list") files, $parallel at a time, $seconds s each at most ($algorithm)" >&2
xargs -P "$parallel" -I{} bash -c 'run "$1" '"$seconds"' 1,10,30,'"$seconds"' > "'"$tmp"'/$(basename "$1").row"; echo "  done $(basename "$1")" >&2' _ {} < "$tmp/list"
echo "RockSample[7,8] alone for $long s" >&2
run "$files/RockSample_7_8.pomdp" "$long" "30,120,$long" > "$tmp/long.row"

{
  echo "# $algorithm on the shared POMDP benchmarks"
  echo
  echo "Machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(free -g | awk '/Mem:/{print $2}') GiB;"
  echo "run $(date -u +%Y-%m-%d) with \`bench/run_pomdp_bench.sh $seconds $parallel $algorithm $long\` ($parallel file(s) at a time, one core each),"
  echo "git $commit${dirty:+ (with uncommitted changes to core/ or bench/)}."
  echo
  echo "Bounds are lower / upper at the initial belief. 'to gap' is the time to reach a gap of 1e-3."
  echo "'SARSOP's lower reached' gives, for each lower bound SARSOP reached in its time (below), when"
  echo "this solver first reached it (a figure stands for anything within half a unit of its last digit)."
  echo
  echo "| problem | S | A | O | load s | to gap | 1 s | 10 s | 30 s | ${seconds} s | alpha | peak MiB | SARSOP's lower reached |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
  while read -r f; do cat "$tmp/$(basename "$f").row"; done < "$tmp/list"
  echo
  echo "## RockSample[7,8] for $long s"
  echo
  echo "Run alone after the table (one core), \`pomdp_bench RockSample_7_8.pomdp --seconds $long --checkpoints 30,120,$long\`:"
  echo
  echo "| problem | S | A | O | load s | to gap | 30 s | 120 s | $long s | alpha | peak MiB | SARSOP's lower reached |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
  cat "$tmp/long.row"
  echo
  echo "## The figures to race"
  echo
  echo "SARSOP 0.96 on a machine of this kind, one core, bounds at b0 (from the shared benchmarks' README):"
  echo
  echo "| problem | SARSOP time | SARSOP lower | SARSOP upper |"
  echo "|---|---|---|---|"
  echo "$sarsop" | awk -F'|' '{ gsub(",", " s, ", $2); gsub(",", ", ", $3); print "| " $1 " | " $2 " s | " $3 " | " $4 " |" }'
} > "$out"
echo "wrote $out" >&2
