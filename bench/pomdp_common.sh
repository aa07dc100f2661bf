# Sourced by the POMDP bench scripts (with $root set): where the shared benchmark files are,
# SARSOP's figures on them, and the --race argument pomdp_bench takes to time when a solver
# first reaches those.

# $ASPECTLAB_SHARED, next to the checkout, or next to the local repository it was cloned from
# (as tests/CMakeLists.txt looks).
pomdp_files_dir() {
  local origin candidate
  origin=$(git -C "$root" remote get-url origin 2>/dev/null || true)
  for candidate in "${ASPECTLAB_SHARED:-}" "$root/../shared" ${origin:+"$origin/../shared"}; do
    [[ -n $candidate && -d $candidate/benchmarks/pomdp ]] && { (cd "$candidate/benchmarks/pomdp" && pwd); return; }
  done
  echo "no shared POMDP benchmarks found (set ASPECTLAB_SHARED to the directory holding benchmarks/pomdp)" >&2
  return 1
}
# SARSOP 0.96 on a machine of this kind, one core (../shared/benchmarks/pomdp/README.md):
# file | its times | its lower bounds there | its upper bounds there
sarsop="cassandra_tiger.95.POMDP|0.01|19.3711|19.3721 (exact)
cassandra_shuttle.95.POMDP|<0.01|32.889|32.8897 (exact)
cassandra_parr95.95.POMDP|<0.01|7.2001|7.2010 (exact)
cassandra_cheese.95.POMDP|0.01|3.4853|3.4862 (exact)
nova_paint_95.pomdp|0.02|3.2936|3.2946 (exact)
cassandra_4x3.95.POMDP|0.47|1.8899|1.8909 (exact)
RockSample_4_4.pomdp|0.29|17.9245|17.9245 (exact)
nova_tiger_grid.pomdp|30,120|2.1278,2.1500|2.4072, 2.4029
sarsop_Hallway.pomdp|30,120|0.9887,0.9959|1.2076, 1.2052
sarsop_Hallway2.pomdp|30,120|0.3370,0.3699|0.9091, 0.9019
RockSample_5_5.pomdp|30,120|19.2369,19.2369|20.6493, 20.2671
RockSample_5_7.pomdp|30,120|23.9184,24.5109|27.3612, 26.9146
RockSample_7_8.pomdp|30,300|20.0279,20.9775|25.5511, 24.9586
sarsop_TagAvoid.pomdp|30,120|-6.2011,-6.1799|-1.8346, -2.1605
nova_tag.pomdp|30|-6.2179|-1.7890
libpomdp_auvnavigation2d.pomdp|30,120|730.96,730.96|754.64, 754.53"
race_of() {  # the --race argument for one file, or nothing (none either where SARSOP was exact)
  echo "$sarsop" | awk -F'|' -v f="$1" '$1 == f && $4 !~ /exact/ {
    n = split($2, t, ","); split($3, l, ","); s = "";
    for (i = 1; i <= n; i++) s = s (i > 1 ? "," : "") t[i] "=" l[i];
    print s }'
}
