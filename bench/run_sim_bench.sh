#!/usr/bin/env bash
# Runs sim_bench on the uBot scene and writes bench/results/sim.md with the machine it ran on.
# Usage: bench/run_sim_bench.sh [REPETITIONS]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
reps=${1:-30}
bin="${SIM_BENCH:-$root/build/sim_bench}"
out="$root/bench/results/sim.md"
[[ -x $bin ]] || { echo "build first: ./lab test (or cmake --build build)"; exit 2; }
table=$("$bin" "$root/data" "$reps")
{
  echo "# The simulated world's speed (uBot two-box scene, 640x480 camera)"
  echo
  echo "Machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(free -g | awk '/Mem:/{print $2}') GiB;"
  echo "run $(date -u +%Y-%m-%d) with \`bench/run_sim_bench.sh $reps\` (one core), git $(git -C "$root" describe --always --dirty)."
  echo
  echo "Targets (issue 4): physics >= 100x real time with the robot; render + detection < 10 ms a frame;"
  echo "a headless recognition trial of 4-6 skills < 0.5 s wall."
  echo
  echo "$table"
  echo
  echo "Physics: ODE 0.16 quickstep, 20 iterations, 2 ms steps; controllers every 10 ms. The skill rows"
  echo "include the observation (render + detect) after the skill; a trial's wall time is its skills'"
  echo "plus one observation each, so 4-6 skills take about 4-6 times a skill's median."
} > "$out"
echo "wrote $out"
