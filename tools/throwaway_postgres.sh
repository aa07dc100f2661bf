#!/usr/bin/env bash
# A throwaway PostgreSQL cluster for the tests (Debian's postgresql): initdb in a temporary
# folder as an unprivileged user, listening on a free loopback port only, trust authentication
# for that one local user. Prints the maintenance URL; `stop DIR` stops it and removes the folder.
#   url=$(tools/throwaway_postgres.sh start DIR)   ... tests ...   tools/throwaway_postgres.sh stop DIR
set -euo pipefail
cmd=${1:?start DIR | stop DIR}
dir=${2:?a folder of its own}
bin=$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -1)
[[ -x $bin/initdb ]] || { echo "throwaway_postgres: no initdb under /usr/lib/postgresql (apt install postgresql)" >&2; exit 1; }
# PostgreSQL refuses to run as root: run it as nobody then.
as_owner=()
[[ $(id -u) == 0 ]] && as_owner=(setpriv --reuid=nobody --regid=nogroup --clear-groups --)
case $cmd in
  start)
    mkdir -p "$dir"
    # (When root runs this, nobody owns the cluster: every folder above DIR must let it through.)
    [[ $(id -u) == 0 ]] && chown nobody:nogroup "$dir"
    port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
    "${as_owner[@]}" "$bin/initdb" -D "$dir/data" --username=aspectlab --auth=trust --encoding=UTF8 --no-locale \
      >"$dir/initdb.log" 2>&1 || { cat "$dir/initdb.log" >&2; exit 1; }
    # Loopback only, the socket in its own folder; fsync off: a test cluster need not survive a crash.
    "${as_owner[@]}" "$bin/pg_ctl" -D "$dir/data" -l "$dir/server.log" -w -t 30 \
      -o "-c listen_addresses=127.0.0.1 -p $port -c unix_socket_directories=$dir -c fsync=off -c max_connections=200" \
      start >/dev/null || { cat "$dir/server.log" >&2; exit 1; }
    echo "postgresql://aspectlab@127.0.0.1:$port/postgres"
    ;;
  stop)
    [[ -d $dir/data ]] && "${as_owner[@]}" "$bin/pg_ctl" -D "$dir/data" -m fast -w stop >/dev/null 2>&1 || true
    rm -rf "$dir"
    ;;
  *) echo "throwaway_postgres: start DIR | stop DIR" >&2; exit 2 ;;
esac
