#!/usr/bin/env bash
# Runs pomdp_bench on every shared benchmark file and writes bench/results/pomdp-ALGORITHM.md
# with the machine it ran on. Usage: bench/run_pomdp_bench.sh [SECONDS] [PARALLEL] [ALGORITHM]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds=${1:-60}
parallel=${2:-1}
algorithm=${3:-hsvi2-mixed}
files="$root/../shared/benchmarks/pomdp"
bin="${POMDP_BENCH:-$root/build/pomdp_bench}"
out="$root/bench/results/pomdp-$algorithm.md"
[[ -x $bin ]] || { echo "build first: ./lab test (or cmake --build build)"; exit 2; }
tmp=$(mktemp -d)
ls "$files"/*.pomdp "$files"/*.POMDP | sort > "$tmp/list"
cat "$tmp/list" | xargs -P "$parallel" -I{} sh -c "'$bin' '{}' --seconds $seconds --checkpoints 1,10,30,$seconds --algorithm $algorithm > '$tmp/'\$(basename '{}').row 2>/dev/null || true"
{
  echo "# $algorithm on the shared POMDP benchmarks"
  echo
  echo "Machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(free -g | awk '/Mem:/{print $2}') GiB;"
  echo "run $(date -u +%Y-%m-%d) with \`bench/run_pomdp_bench.sh $seconds $parallel $algorithm\` ($parallel file(s) at a time, one core each),"
  echo "git $(git -C "$root" describe --always --dirty)."
  echo
  echo "Bounds are lower / upper at the initial belief. 'to gap' is the time to reach a gap of 1e-3."
  echo
  echo "| problem | S | A | O | load s | to gap | 1 s | 10 s | 30 s | ${seconds} s | alpha | peak MiB |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
  for f in $(cat "$tmp/list"); do cat "$tmp/$(basename "$f").row"; done
  echo
  echo "## The figures to race"
  echo
  echo "SARSOP 0.96 on a machine of this kind, one core, bounds at b0 (from the shared benchmarks' README):"
  echo
  echo "| problem | SARSOP time | SARSOP lower / upper |"
  echo "|---|---|---|"
  echo "| cassandra_tiger.95.POMDP | 0.01 s | 19.3711 / 19.3721 (exact) |"
  echo "| cassandra_shuttle.95.POMDP | <0.01 s | 32.889 / 32.8897 (exact) |"
  echo "| cassandra_parr95.95.POMDP | <0.01 s | 7.2001 / 7.2010 (exact) |"
  echo "| cassandra_cheese.95.POMDP | 0.01 s | 3.4853 / 3.4862 (exact) |"
  echo "| nova_paint_95.pomdp | 0.02 s | 3.2936 / 3.2946 (exact) |"
  echo "| cassandra_4x3.95.POMDP | 0.47 s | 1.8899 / 1.8909 (exact) |"
  echo "| RockSample_4_4.pomdp | 0.29 s | 17.9245 / 17.9245 (exact) |"
  echo "| nova_tiger_grid.pomdp | 30 s | 2.1278 / 2.4072 |"
  echo "| sarsop_Hallway.pomdp | 30 s | 0.9887 / 1.2076 |"
  echo "| sarsop_Hallway2.pomdp | 30 s | 0.3370 / 0.9091 |"
  echo "| RockSample_5_5.pomdp | 30 s | 19.2369 / 20.6493 |"
  echo "| RockSample_5_7.pomdp | 30 s | 23.9184 / 27.3612 |"
  echo "| RockSample_7_8.pomdp | 30 s / 300 s | 20.0279 / 25.5511, 20.9775 / 24.9586 |"
  echo "| sarsop_TagAvoid.pomdp | 30 s | -6.2011 / -1.8346 |"
  echo "| nova_tag.pomdp | 30 s | -6.2179 / -1.7890 |"
  echo "| libpomdp_auvnavigation2d.pomdp | 30 s | 730.96 / 754.64 |"
} > "$out"
rm -rf "$tmp"
echo "wrote $out"
