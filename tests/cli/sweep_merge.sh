#!/usr/bin/env bash
# sweep_merge.sh CLI SOURCE_DIR OUT: shards of a sweep (`--runs A:B`, as
# the jobs of a job array run them) joined by `blockflow sweep merge` are
# the bytes of one invocation of every run, in CSV and in .mat; a run that
# no shard holds is bad input (exit 2, naming the runs) and nothing is
# written; a shard is never overwritten (exit 1).
set -u
cli=$1; src=$2; out=$3
rm -rf "$out" && mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
s=$src/tests/data/study/monte_carlo.sweep.yaml

"$cli" sweep "$s" --out "$out/whole.csv" --threads 2 -q > /dev/null || fail "the whole sweep"
"$cli" sweep "$s" --runs 0:9 --out "$out/a.csv" --threads 1 -q > /dev/null || fail "shard a"
"$cli" sweep "$s" --runs 9:17 --out "$out/b.csv" --threads 2 -q > /dev/null || fail "shard b"
"$cli" sweep "$s" --runs 17: --out "$out/c.csv" --threads 2 -q > /dev/null || fail "shard c"
said=$("$cli" sweep merge "$s" "$out/c.csv" "$out/a.csv" "$out/b.csv" --out "$out/merged.csv") || fail "merge: $said"
grep -q "^24 runs, 0 failed$" <<<"$said" || fail "no aggregate: $said"
grep -q "^wrote $out/merged.csv$" <<<"$said" || fail "no wrote: $said"
cmp "$out/whole.csv" "$out/merged.csv" || fail "the merged summary differs from the whole sweep's"

# A build without matio cannot write .mat: the sweep says so, and so would the merge.
if "$cli" sweep "$s" --out "$out/whole.mat" --threads 2 -q > /dev/null 2>&1; then
  "$cli" sweep merge "$s" "$out/a.csv" "$out/b.csv" "$out/c.csv" --out "$out/merged.mat" > /dev/null ||
    fail "merge into .mat"
  cmp "$out/whole.mat" "$out/merged.mat" || fail "the merged .mat differs from the whole sweep's"
fi

gap=$("$cli" sweep merge "$s" "$out/a.csv" "$out/c.csv" --out "$out/gap.csv" 2>&1); rc=$?
[ $rc -eq 2 ] || fail "a missing shard: exit $rc, expected 2: $gap"
grep -q "no shard holds runs 9 to 16 (8 of 24)" <<<"$gap" || fail "a missing shard: $gap"
[ ! -e "$out/gap.csv" ] || fail "a refused merge wrote its summary"

before=$(cksum < "$out/a.csv")
own=$("$cli" sweep merge "$s" "$out/a.csv" "$out/b.csv" "$out/c.csv" --out "$out/a.csv" 2>&1); rc=$?
[ $rc -eq 1 ] || fail "merging over a shard: exit $rc, expected 1: $own"
grep -q "it is one of the inputs" <<<"$own" || fail "merging over a shard: $own"
[ "$(cksum < "$out/a.csv")" = "$before" ] || fail "the shard was overwritten"
echo ok
