#!/usr/bin/env bash
# The lab's two-box POMDPs (recognition, Eq. 5.5; goal, Eq. 5.3) from the default learned model,
# solved as the lab solves them (hsvi2, closed policy, 2,000 backups) with the least likely
# observations merged (--merge-observations SHARE) and without, one after the other on the same
# run. For each: the solve's time and its ratio to merging none, the bounds at b0, and the mean
# discounted reward of acting by the policy (2,000 runs, seed 1). Prints a markdown table.
#   bench/run_pomdp_merge.sh [SHARE...]   (default: 0 0.001 0.01)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="$root/build/aspectlab"
[[ -x $bin ]] || { echo "build aspectlab first: cmake --build build" >&2; exit 2; }
(($# > 0)) || set -- 0 0.001 0.01
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin" export-pomdp --task recognize --data "$root/data" > "$tmp/recognize.pomdp"
"$bin" export-pomdp --task goal --data "$root/data" > "$tmp/goal.pomdp"
echo "| task | merged share | solve s | / none | lower | upper | acting by it (2,000 runs) | alpha |"
echo "|---|---:|---:|---:|---:|---:|---|---:|"
for task in recognize goal; do
  none=""
  for share in "$@"; do
    row=$("$bin" solve "$tmp/$task.pomdp" --algorithm hsvi2 --closed-policy --backups 2000 \
      --merge-observations "$share" --simulate 2000 --json 2>/dev/null |
      python3 -c 'import json,sys; j=json.load(sys.stdin); s=j["simulation"]
print(j["time_s"], "%.4f" % j["lower"], "%.4f" % j["upper"], "%.4f ± %.4f" % (s["mean_reward"], s["ci95"]), j["alpha_vectors"])')
    read -r s lower upper mean pm ci vectors <<< "$row"
    [[ -n $none ]] || none=$s
    ratio=$(python3 -c "print('%.2f' % ($s / $none))")
    printf '| %s | %s | %.2f | %s | %s | %s | %s %s %s | %s |\n' "$task" "$share" "$s" "$ratio" "$lower" "$upper" \
      "$mean" "$pm" "$ci" "$vectors"
  done
done
