#!/usr/bin/env bash
# ./lab run from another folder reads and writes the files it is given there, not in the checkout.
set -euo pipefail
lab=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$lab" export-pomdp --model two-boxes >task.pomdp
"$lab" solve task.pomdp --backups 50 --policy-out p.json --json >solved.json
[[ -s p.json ]] || { echo "FAIL: p.json was not written in the caller's folder $work" >&2; exit 1; }
grep -q '"lower"' solved.json || { echo "FAIL: solve printed no bounds" >&2; cat solved.json >&2; exit 1; }
checkout=$(cd "$(dirname "$lab")" && pwd)
[[ ! -e $checkout/p.json ]] || { echo "FAIL: p.json landed in the checkout" >&2; exit 1; }
echo "ok: ./lab read task.pomdp and wrote p.json in $work"
