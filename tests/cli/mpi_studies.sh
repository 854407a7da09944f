#!/usr/bin/env bash
# mpi_studies.sh CLI SOURCE_DIR OUT: `mpirun -np N blockflow sweep` and
# `tune` against one process (docs/cluster.md#mpi): the sweep's summary is
# the same bytes for 1 and 3 ranks and 1 or 2 threads a rank, for a Monte
# Carlo and for a grid whose runs partly fail, and so are the saved runs;
# the tune's overlay, history and plot are the same bytes; ranks that read
# different study files are refused (exit 2) before any run; a rank killed
# mid-sweep leaves a summary of the finished runs, each the row the
# one-process sweep has for it, ending in its "# stopped:" line.
set -u
cli=$1; src=$2; out=$3
rm -rf "$out" && mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
mpi() { mpirun --allow-run-as-root --oversubscribe "$@"; }
study=$src/tests/data/study
cat > "$out/failing.sweep.yaml" <<YAML
file_format: 1
diagram: $study/fragile.yaml
grid:
  fuse.k: [100, 300, 200, 400, 50, 250, 120]
  want.value: [1, 2, 3]
metrics:
  - {name: miss, rms: miss.y}
  - {name: worst, max: x.y}
YAML

for s in "$study/monte_carlo.sweep.yaml" "$out/failing.sweep.yaml"; do
  name=$(basename "$s" .sweep.yaml)
  "$cli" sweep "$s" --out "$out/$name.one.csv" --save-runs "$out/$name.one.runs" --threads 2 -q > /dev/null ||
    [ "$name" = failing ] || fail "$name: the one-process sweep"
  for ranks in 1 3; do
    for threads in 1 2; do
      said=$(mpi -np $ranks "$cli" sweep "$s" --out "$out/$name.$ranks.$threads.csv" \
               --save-runs "$out/$name.$ranks.$threads.runs" --threads $threads -q 2>&1) ||
        fail "$name -np $ranks, $threads threads: exit $?: $said"
      grep -q "^ranks: $ranks$" <<<"$said" || fail "$name -np $ranks: $said"
      cmp "$out/$name.one.csv" "$out/$name.$ranks.$threads.csv" ||
        fail "$name: the summary of $ranks ranks of $threads threads differs"
      diff -r "$out/$name.one.runs" "$out/$name.$ranks.$threads.runs" > /dev/null ||
        fail "$name: the saved runs of $ranks ranks of $threads threads differ"
    done
  done
done
grep -q '"failed: ' "$out/failing.one.csv" || fail "the failing grid has no failed run"

# A tune: the same files from 1 process of 2 threads and from 1 and 3
# ranks, each run in its own directory (the overlay names its own path).
t=$study/pd.tune.yaml
(mkdir -p "$out/tune.one" && cd "$out/tune.one" && "$cli" tune "$t" --threads 2 -q > /dev/null) || fail "the tune"
for ranks in 1 3; do
  said=$(mkdir -p "$out/tune.$ranks" && cd "$out/tune.$ranks" && mpi -np $ranks "$cli" tune "$t" --threads 1 -q 2>&1) ||
    fail "tune -np $ranks: exit $?: $said"
  grep -q "^ranks: $ranks$" <<<"$said" || fail "tune -np $ranks: $said"
  diff -r "$out/tune.one/out" "$out/tune.$ranks/out" || fail "the tune's files from $ranks ranks differ"
done
said=$(cd "$out" && mpi -np 1 "$cli" tune "$t" --out-dir "$out/tune.mixed" -q : -np 1 "$cli" tune \
         "$study/kp.tune.yaml" --out-dir "$out/tune.mixed" -q 2>&1); rc=$?
[ $rc -eq 2 ] || fail "a tune of different files: exit $rc, expected 2: $said"
grep -q "rank 1 read other contents of the study's files" <<<"$said" || fail "a tune of different files: $said"
[ ! -e "$out/tune.mixed" ] || fail "a refused tune wrote"

# Rank 2 reads another sweep file (the same sweep, one comment more) than
# ranks 0 and 1.
s=$study/monte_carlo.sweep.yaml
{ sed "s|^diagram: pd_loop.yaml|diagram: $study/pd_loop.yaml|" "$s"; echo "# another copy"; } > "$out/other.sweep.yaml"
said=$(mpi -np 2 "$cli" sweep "$s" --out "$out/mixed.csv" -q : -np 1 "$cli" sweep "$out/other.sweep.yaml" \
         --out "$out/mixed.csv" -q 2>&1); rc=$?
[ $rc -eq 2 ] || fail "different files: exit $rc, expected 2: $said"
grep -q "rank 2 read other contents of the study's files .* than rank 0: every rank must see the same files; nothing was run" \
  <<<"$said" || fail "different files: $said"
[ ! -e "$out/mixed.csv" ] || fail "a refused sweep wrote a summary"

# The same sweep, diagram and subsystem file names in two directories; the
# subsystem's gain differs: rank 1 read another subsystem file.
for d in a b; do
  mkdir -p "$out/$d"
  printf 'file_format: 1\ninputs: {u: g.u}\noutputs: {y: g.y}\nblocks:\n  g: {type: gain, k: %s}\n' \
    "$([ $d = a ] && echo 2 || echo 3)" > "$out/$d/sub.yaml"
  printf 'file_format: 1\nt_end: 1\nblocks:\n  src: {type: step}\n  s: {type: subsystem, file: sub.yaml}\nconnections: [src.y -> s.u]\nlog: [s.y]\n' \
    > "$out/$d/d.yaml"
  printf 'file_format: 1\ndiagram: d.yaml\ngrid:\n  src.final: [1, 2]\nmetrics:\n  - {name: y, final: s/g.y}\n' \
    > "$out/$d/s.sweep.yaml"
done
"$cli" sweep "$out/a/s.sweep.yaml" --out "$out/a/one.csv" -q > /dev/null || fail "the subsystem sweep"
said=$(mpi -np 1 "$cli" sweep "$out/a/s.sweep.yaml" --out "$out/sub.csv" -q : -np 1 "$cli" sweep \
         "$out/b/s.sweep.yaml" --out "$out/sub.csv" -q 2>&1); rc=$?
[ $rc -eq 2 ] || fail "different subsystem files: exit $rc, expected 2: $said"
grep -q "rank 1 read other contents of the study's files" <<<"$said" || fail "different subsystem files: $said"

# Rank 1 killed once the summary in progress has rows.
s=$src/tests/cli/slow.sweep.yaml
"$cli" sweep "$s" --out "$out/slow.one.csv" --threads 2 -q > /dev/null || fail "the slow sweep"
mpi -np 3 "$cli" sweep "$s" --out "$out/killed.csv" --threads 1 -q > "$out/killed.log" 2>&1 &
job=$!
for _ in $(seq 300); do
  [ -f "$out/killed.csv" ] && [ "$(wc -l < "$out/killed.csv")" -ge 4 ] && break
  sleep 0.1
done
victim=""
for p in $(pgrep -f "blockflow sweep $s"); do
  tr '\0' '\n' < /proc/$p/environ 2>/dev/null | grep -qx OMPI_COMM_WORLD_RANK=1 && victim=$p
done
[ -n "$victim" ] || fail "no rank 1 to kill"
kill -9 "$victim"
wait $job
rc=$?
[ $rc -ne 0 ] || fail "a job with a killed rank exited 0"
tail -n 1 "$out/killed.csv" | grep -Eq '^# stopped: (interrupted by SIG[A-Z]+ after|running,) [0-9]+ of 40 runs' ||
  fail "the summary does not say it stopped: $(tail -n 1 "$out/killed.csv")"
kept=$(sed '1d;$d' "$out/killed.csv")
[ -n "$kept" ] || fail "no finished run was kept"
head -n 1 "$out/killed.csv" | cmp - <(head -n 1 "$out/slow.one.csv") || fail "the header differs"
while IFS= read -r row; do
  grep -qxF "$row" "$out/slow.one.csv" || fail "a kept row is not the one-process sweep's: $row"
done <<<"$kept"
echo "ok: $(wc -l <<<"$kept") of 40 runs kept after rank 1 was killed"
