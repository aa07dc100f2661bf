#!/usr/bin/env bash
# The HTTP front under load, against nginx on the same files in the same run (issue 17).
# Starts `aspectlab serve` and nginx on free loopback ports, drives both with wrk, and writes
# bench/results/http.md with the machine it ran on.
# Usage: bench/run_http_bench.sh [SECONDS_PER_RUN]      (needs wrk and nginx: apt install wrk nginx)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
secs=${1:-10}
bin="${ASPECTLAB_BINARY:-$root/build/aspectlab}"
out="${HTTP_BENCH_OUT:-$root/bench/results/http.md}"
web="$root/web/dist"
for tool in wrk nginx python3; do
  command -v "$tool" >/dev/null || { echo "needs $tool (apt install wrk nginx)"; exit 2; }
done
[[ -x $bin && -f $web/index.html ]] || { echo "build first: ./lab test"; exit 2; }

work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  [[ -f $work/nginx.pid ]] && kill "$(cat "$work/nginx.pid")" 2>/dev/null || true
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }
wait_port() { for _ in $(seq 100); do (exec 3<>/dev/tcp/127.0.0.1/"$1") 2>/dev/null && return 0; sleep 0.1; done; return 1; }

echo "filling a store with 300 trials" >&2
"$bin" experiment box-recognition --trials 300 --seed 1 --db "$work/lab.db" --data "$root/data" >/dev/null

lab_port=$(free_port)
"$bin" serve --port "$lab_port" --db "$work/lab.db" --data "$root/data" --web "$web" >"$work/serve.log" 2>&1 &
lab_pid=$!
pids+=("$lab_pid")

nginx_port=$(free_port)
mkdir -p "$work/nginx"
cat >"$work/nginx.conf" <<EOF
worker_processes $(nproc);
pid $work/nginx.pid;
error_log $work/nginx/error.log;
events { worker_connections 4096; }
http {
  include /etc/nginx/mime.types;
  access_log off;
  sendfile on;
  tcp_nopush on;
  keepalive_timeout 65;
  keepalive_requests 100000;
  client_body_temp_path $work/nginx/body;
  proxy_temp_path $work/nginx/proxy;
  fastcgi_temp_path $work/nginx/fastcgi;
  uwsgi_temp_path $work/nginx/uwsgi;
  scgi_temp_path $work/nginx/scgi;
  server { listen 127.0.0.1:$nginx_port; root $web; }
}
EOF
nginx -c "$work/nginx.conf" -p "$work/nginx"
wait_port "$lab_port" && wait_port "$nginx_port" || { echo "a server did not start"; cat "$work/serve.log"; exit 1; }

# wrk's summary: requests/s and the 99th percentile latency in ms.
rps() { awk '/Requests\/sec/{print $2}'; }
p99_ms() {
  awk '$1=="99%"{v=$2; if (v ~ /us$/) {sub(/us/,"",v); v/=1000} else if (v ~ /ms$/) {sub(/ms/,"",v)} else if (v ~ /s$/) {sub(/s/,"",v); v*=1000}; printf "%.2f", v}'
}
run_wrk() {  # connections url -> wrk output
  local c=$1 url=$2 t=2
  ((c < 2)) && t=1
  wrk -t"$t" -c"$c" -d"${secs}s" --latency "$url"
}

static_rows=""
for c in 1 10 100; do
  echo "GET / at $c connections" >&2
  lab=$(run_wrk "$c" "http://127.0.0.1:$lab_port/" | rps)
  ngx=$(run_wrk "$c" "http://127.0.0.1:$nginx_port/" | rps)
  ratio=$(awk -v a="$lab" -v b="$ngx" 'BEGIN{printf "%.2f", a/b}')
  static_rows+="| GET / | $c | $lab | $ngx | $ratio |"$'\n'
done

echo "/api/v1/trials?page_size=20 at 100 connections" >&2
trials=$(run_wrk 100 "http://127.0.0.1:$lab_port/api/v1/trials?page_size=20")
trials_rps=$(rps <<<"$trials")
trials_p99=$(p99_ms <<<"$trials")

echo "/healthz while /api/v1/trials?page_size=200 is loaded at 100 connections" >&2
run_wrk 100 "http://127.0.0.1:$lab_port/api/v1/trials?page_size=200" >"$work/load.txt" &
load_pid=$!
sleep 1
health=$(wrk -t1 -c1 -d"$((secs - 2))s" --latency "http://127.0.0.1:$lab_port/healthz")
wait "$load_pid"
health_p99=$(p99_ms <<<"$health")
health_rps=$(rps <<<"$health")
load_rps=$(rps <"$work/load.txt")

echo "300 WebSocket clients that never read" >&2
rss_kb() { awk '/VmRSS/{print $2}' "/proc/$lab_pid/status"; }
ws_report=$(python3 "$root/bench/ws_flood.py" "$lab_port" 300 "$lab_pid")
slow_closed=$(grep -c "slow-client\|has not taken a message" "$work/serve.log" || true)

{
  echo "# The HTTP front under load, beside nginx (issue 17)"
  echo
  echo "Machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(free -g | awk '/Mem:/{print $2}') GiB;"
  echo "run $(date -u +%Y-%m-%d) with \`bench/run_http_bench.sh $secs\` ($secs s per wrk run), git $(git -C "$root" describe --always --dirty)."
  echo "$(wrk --version 2>&1 | head -1 | cut -d' ' -f1-2); $(nginx -v 2>&1 | cut -d: -f2 | sed 's/^ //') with $(nproc) workers, sendfile,"
  echo "keep-alive, no access log; aspectlab with its defaults (2 network threads, one REST handler thread per core)."
  echo "wrk, the servers and the load share the machine's cores, the same for both servers."
  echo
  echo "Targets: static GET / >= 0.8x nginx at 1, 10 and 100 connections; /trials?page_size=20 p99 < 50 ms"
  echo "at 100 connections; /healthz p99 < 10 ms while /trials is loaded; 300 never-reading WebSocket"
  echo "clients: RSS bounded, and back within 20% of the baseline after they leave."
  echo
  echo "## Static files"
  echo
  echo "| request | connections | aspectlab req/s | nginx req/s | ratio |"
  echo "|---|---:|---:|---:|---:|"
  printf '%s' "$static_rows"
  echo
  echo "## REST under load"
  echo
  echo "| measure | value |"
  echo "|---|---:|"
  echo "| /api/v1/trials?page_size=20, 100 connections: req/s | $trials_rps |"
  echo "| /api/v1/trials?page_size=20, 100 connections: p99 | $trials_p99 ms |"
  echo "| /api/v1/trials?page_size=200 load, 100 connections: req/s | $load_rps |"
  echo "| /healthz (1 connection) during that load: req/s | $health_rps |"
  echo "| /healthz during that load: p99 | $health_p99 ms |"
  echo
  echo "## WebSocket clients that never read"
  echo
  echo "$ws_report"
  echo
  echo "The server's log counted $slow_closed \"closing a WebSocket client\" warnings for clients that took no"
  echo "message for 10 s while their queue overflowed (it says so at most once a second, with a count)."
} >"$out"
echo "wrote $out" >&2
cat "$out"
