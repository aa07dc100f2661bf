#!/usr/bin/env bash
# Runs pomdp_bench on every shared benchmark file and writes bench/results/pomdp-hsvi2.md
# with the machine it ran on. Usage: bench/run_pomdp_bench.sh [SECONDS] [PARALLEL]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds=${1:-60}
parallel=${2:-1}
files="$root/../shared/benchmarks/pomdp"
bin="${POMDP_BENCH:-$root/build/pomdp_bench}"
out="$root/bench/results/pomdp-hsvi2.md"
[[ -x $bin ]] || { echo "build first: ./lab test (or cmake --build build)"; exit 2; }
tmp=$(mktemp -d)
ls "$files"/*.pomdp "$files"/*.POMDP | sort > "$tmp/list"
cat "$tmp/list" | xargs -P "$parallel" -I{} sh -c "'$bin' '{}' --seconds $seconds --checkpoints 1,10,$seconds > '$tmp/'\$(basename '{}').row 2>/dev/null || true"
{
  echo "# HSVI2 on the shared POMDP benchmarks"
  echo
  echo "Machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(free -g | awk '/Mem:/{print $2}') GiB;"
  echo "run $(date -u +%Y-%m-%d) with \`bench/run_pomdp_bench.sh $seconds $parallel\` ($parallel file(s) at a time, one core each),"
  echo "git $(git -C "$root" describe --always --dirty)."
  echo
  echo "Bounds are lower / upper at the initial belief. 'to gap' is the time to reach a gap of 1e-3."
  echo
  echo "| problem | S | A | O | load s | to gap | 1 s | 10 s | ${seconds} s | alpha | peak MiB |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|"
  for f in $(cat "$tmp/list"); do cat "$tmp/$(basename "$f").row"; done
} > "$out"
rm -rf "$tmp"
echo "wrote $out"
