#!/usr/bin/env bash
# Sweep throughput into each store: box-recognition (MI, model world) as TRIALS trials in 4
# shards, run by `aspectlab sweep --engine local` with 1, 2 and 4 worker processes, into a fresh
# SQLite file and a fresh database of a throwaway PostgreSQL cluster (tools/throwaway_postgres.sh);
# and the store's cost per trial: the same batch in one process with no store, into SQLite and
# into PostgreSQL. Prints a Markdown table (trials per second; ms per trial).
#   bench/run_sweep_bench.sh [TRIALS]        (default 4000)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${ASPECTLAB_BINARY:-$root/build/aspectlab}"
trials=${1:-4000}
work=$(mktemp -d /tmp/aspectlab-sweep-bench.XXXXXX)
chmod 755 "$work"  # the cluster runs as nobody when we are root: it must reach its folder
pg="$work/pg"
trap '"$root/tools/throwaway_postgres.sh" stop "$pg"; rm -rf "$work"' EXIT
cluster=$("$root/tools/throwaway_postgres.sh" start "$pg")
export ASPECTLAB_DATA="$root/data"
cat >"$work/sweep.json" <<JSON
{"name": "bench", "experiments": [{"experiment": "box-recognition", "shards": 4,
  "parameters": {"planner": "mi", "world": "model", "trials": $trials, "seed": 1}}]}
JSON
n=0
fresh_store() {  # sqlite | postgresql: sets db to a fresh store's --db value
  n=$((n + 1))
  if [[ $1 == sqlite ]]; then db="$work/bench-$n.db"; return; fi
  psql -q "$cluster" -c "CREATE DATABASE bench_$n" >/dev/null
  db="${cluster%/*}/bench_$n"
}
calc() { python3 -c "print($1)"; }
seconds() { local t0 t1; t0=$(date +%s.%N); "$@" >/dev/null 2>&1; t1=$(date +%s.%N); calc "$t1 - $t0"; }

echo "| store | 1 worker | 2 workers | 4 workers |"
echo "|---|---:|---:|---:|"
for backend in sqlite postgresql; do
  row="| $backend |"
  for w in 1 2 4; do
    fresh_store $backend
    s=$(seconds "$bin" sweep "$work/sweep.json" --engine local --workers $w --db "$db" --out "$work/out")
    row="$row $(printf '%.0f' "$(calc "$trials / $s")") trials/s |"
  done
  echo "$row"
done
echo
none=$(seconds "$bin" experiment box-recognition --planner mi --trials "$trials" --seed 1)
echo "| store | one process, $trials trials | store cost per trial |"
echo "|---|---:|---:|"
echo "| none | $(printf '%.2f' "$none") s | - |"
for backend in sqlite postgresql; do
  fresh_store $backend
  s=$(seconds "$bin" experiment box-recognition --planner mi --trials "$trials" --seed 1 --db "$db")
  echo "| $backend | $(printf '%.2f' "$s") s | $(printf '%.3f' "$(calc "($s - $none) * 1000 / $trials")") ms |"
done
steps=$(python3 -c "import sqlite3; print(round(sqlite3.connect('$work/bench-1.db').execute('SELECT avg(c) FROM (SELECT count(*) AS c FROM trial_steps GROUP BY trial_id)').fetchone()[0], 2))")
echo
echo "Each trial stores one trial row and its steps ($steps on average): one commit each."
