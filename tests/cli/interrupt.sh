#!/usr/bin/env bash
# interrupt.sh SIGNAL CODE CSV -- COMMAND...
# Starts COMMAND (a long `blockflow run ... --out CSV`), sends it SIGNAL
# once CSV has rows, and fails unless it exits with CODE, says on stderr in
# one line that it was interrupted, and leaves a well-formed CSV: a header,
# whole rows of numbers, and a last line "# stopped: interrupted by SIGNAL
# at t = T s" with T the time of the last row.
set -u
signal=$1 code=$2 csv=$3
shift 4
rm -f "$csv" "$csv.err"
"$@" 2> "$csv.err" &
pid=$!
# Wait for a few rows (at most 20 s).
for _ in $(seq 200); do
  [ -f "$csv" ] && [ "$(wc -l < "$csv")" -gt 3 ] && break
  sleep 0.1
done
kill -s "$signal" "$pid"
wait "$pid"
got=$?
status=0
fail() { echo "$1"; status=1; }
[ "$got" = "$code" ] || fail "expected exit code $code, got $got"
grep -Eq "^interrupted by SIG$signal at t = [0-9.e+-]+ s" "$csv.err" || fail "stderr does not say it was interrupted"
[ "$(wc -l < "$csv.err")" = 1 ] || fail "stderr has more than one line"
last=$(tail -n 1 "$csv")
echo "$last" | grep -Eq "^# stopped: interrupted by SIG$signal at t = [0-9.e+-]+ s$" || fail "last line: $last"
# Every line but the header and the last is a whole row of numbers, and the
# last row's time is the one the last line names.
columns=$(head -n 1 "$csv" | awk -F, '{print NF}')
bad=$(sed '1d;$d' "$csv" | awk -F, -v n="$columns" \
  'NF != n { print; next } { for (i = 1; i <= NF; ++i) if ($i !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/) { print; next } }' | head -n 3)
[ -z "$bad" ] || fail "rows that are not whole: $bad"
t_row=$(sed '$d' "$csv" | tail -n 1 | cut -d, -f1)
t_said=$(echo "$last" | sed -E 's/.* at t = ([0-9.e+-]+) s$/\1/')
awk -v a="$t_row" -v b="$t_said" 'BEGIN { exit !(a - b < 1e-9 && b - a < 1e-9) }' ||
  fail "the last row is at t = $t_row, the last line says $t_said"
if [ "$status" != 0 ]; then echo "--- stderr ---"; cat "$csv.err"; echo "--- tail ---"; tail -n 3 "$csv"; fi
exit $status
