#!/usr/bin/env bash
# Generated RockSample instances larger than the shared ones (bench/make_rocksample.py), solved by
# aspectlab and, when $SARSOP names SARSOP's pomdpsol, by SARSOP in the same run: both at once,
# each pinned to its own core, each with the same solve time after loading. Prints a markdown
# table: load times, the bounds at the end, peak memory, and when aspectlab first reached the
# lower bound SARSOP ended with.
#   [SARSOP=/path/to/pomdpsol] bench/run_rocksample_race.sh [SECONDS=30] [N,K ...]
# (default sizes 8,8 10,10; rocks drawn with seed 1; files under build/bench-rocksample/)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds=${1:-30}
shift || true
(($# > 0)) || set -- 8,8 10,10
bin="$root/build/aspectlab"
[[ -x $bin ]] || { echo "build aspectlab first: cmake --build build --target aspectlab" >&2; exit 2; }
if [[ -n ${SARSOP:-} && ! -x $SARSOP ]]; then echo "SARSOP=$SARSOP is not an executable" >&2; exit 2; fi
dir="$root/build/bench-rocksample"
mkdir -p "$dir"

echo "| problem | states | file MB | load s (aspectlab / SARSOP) | aspectlab ${seconds} s | SARSOP ${seconds} s | aspectlab reached SARSOP's lower bound | peak MiB (aspectlab / SARSOP) |"
echo "|---|---:|---:|---|---|---|---|---|"
for size in "$@"; do
  n=${size%,*} k=${size#*,}
  name="RockSample_${n}_${k}_seed1"
  file="$dir/$name.pomdp"
  [[ -s $file ]] || python3 "$root/bench/make_rocksample.py" "$n" "$k" --seed 1 --out "$file"
  echo "  solving $name for $seconds s" >&2
  taskset -c 0 /usr/bin/time -f "%M" -o "$dir/$name.aspectlab.mem" \
    "$bin" solve "$file" --timeout "$seconds" > "$dir/$name.aspectlab.log" 2>&1 &
  mine=$!
  if [[ -n ${SARSOP:-} ]]; then
    taskset -c 1 /usr/bin/time -f "%M" -o "$dir/$name.sarsop.mem" \
      "$SARSOP" "$file" --timeout "$seconds" --output "$dir/$name.policy" > "$dir/$name.sarsop.log" 2>&1 || true
  fi
  wait "$mine" || true
  states=$(sed -n 's/^states: //p' "$file")
  mb=$(awk -v b="$(stat -c %s "$file")" 'BEGIN { printf "%.0f", b / 1048576 }')
  # aspectlab: "(loaded in X s)", then progress rows "time lower upper gap alpha upper trials".
  load=$(sed -n 's/.*(loaded in \([0-9.]*\) s).*/\1/p' "$dir/$name.aspectlab.log")
  last=$(awk '$1 ~ /^[0-9.]+$/ && NF == 7 { row = $2 " / " $3 } END { print row }' "$dir/$name.aspectlab.log")
  mem=$(( $(tail -1 "$dir/$name.aspectlab.mem") / 1024 ))
  s_load="" s_last="" s_mem="" reached=""
  if [[ -n ${SARSOP:-} ]]; then
    # SARSOP: "loading time : X s", "initialization time : Y s", then rows "time trial backup LB UB ...".
    s_load=$(sed -n 's/.*loading time *: *\([0-9.]*\).*/\1/p' "$dir/$name.sarsop.log" | head -1)
    s_row=$(awk '$1 ~ /^[0-9.]+$/ && NF >= 7 && $4 ~ /^-?[0-9.]+$/ { row = $4 " " $5 } END { print row }' \
      "$dir/$name.sarsop.log")
    s_lb=${s_row% *}
    s_last="${s_row/ / \/ }"
    s_mem=$(( $(tail -1 "$dir/$name.sarsop.mem") / 1024 ))
    reached=$(awk -v lb="$s_lb" '$1 ~ /^[0-9.]+$/ && NF == 7 && $2 + 0 >= lb + 0 { print $1 " s"; exit }' \
      "$dir/$name.aspectlab.log")
    reached=${reached:-not in ${seconds} s}
  fi
  echo "| $name | $states | $mb | $load / ${s_load:-–} | $last | ${s_last:-–} | ${reached:-–} | $mem / ${s_mem:-–} |"
done
