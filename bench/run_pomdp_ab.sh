#!/usr/bin/env bash
# A/B of two pomdp_bench binaries on the same run: for each file, both solve at the same time,
# one core each, so a change is measured against what it changes under the same load. Prints a
# markdown table (bounds at 1 s, 10 s, 30 s and SECONDS; when SARSOP's lower bounds were reached).
#   bench/run_pomdp_ab.sh OLD_BINARY NEW_BINARY [SECONDS=120] [ALGORITHM=hsvi2-mixed] FILE...
# (FILE: a path, or a name among the shared benchmark files.)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
(($# >= 3)) || { sed -n '2,6p' "$0"; exit 2; }
old=$1 new=$2 seconds=$3 algorithm=${4:-hsvi2-mixed}
shift 4 || shift $#
source "$root/bench/pomdp_common.sh"  # pomdp_files_dir, $sarsop and race_of
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp "$old" "$tmp/old" && cp "$new" "$tmp/new"  # either may be rebuilt while this runs

echo "| problem | build | to gap | 1 s | 10 s | 30 s | ${seconds} s | alpha | peak MiB | SARSOP's lower reached |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for f in "$@"; do
  [[ -e $f ]] || f="$(pomdp_files_dir)/$f"
  race=$(race_of "$(basename "$f")")
  for b in old new; do
    "$tmp/$b" "$f" --seconds "$seconds" --checkpoints "1,10,30,$seconds" --algorithm "$algorithm" \
      ${race:+--race "$race"} > "$tmp/$b.row" 2>/dev/null &
  done
  wait
  echo "  done $(basename "$f")" >&2
  for b in old new; do
    # pomdp_bench's row: | problem | S | A | O | load s | to gap | checkpoints... | alpha | MiB | race |
    awk -F'|' -v b="$b" '{ printf "|%s| %s |", $2, b; for (i = 7; i < NF; i++) printf "%s|", $i; print "" }' "$tmp/$b.row"
  done
done
