#!/usr/bin/env bash
# check_failed_run.sh BLOCKFLOW DIAGRAM CSV BLOCK PERIOD T_MIN T_MAX REASON
#
# Runs `BLOCKFLOW run DIAGRAM --out CSV` on a diagram whose simulation must
# fail, and checks, independently of the simulator:
#   - the exit code is 1 (a simulation failure: not 0, not 2, not a signal);
#   - the message says "simulation failed at t = T s in block 'BLOCK'" and
#     matches REASON (grep -E), with T_MIN <= T <= T_MAX;
#   - the CSV has its header, then one complete row (as many fields as the
#     header) per logging period: row k is at t = k * PERIOD, and the last
#     row is the last hit strictly before T, so no row logged before the
#     failure is lost and none after it is invented;
#   - the CSV ends with a line "# stopped: ..." that gives the same time,
#     the block and the reason.
set -u
if [ "$#" -ne 8 ]; then
  echo "usage: $0 BLOCKFLOW DIAGRAM CSV BLOCK PERIOD T_MIN T_MAX REASON" >&2
  exit 2
fi
blockflow=$1 diagram=$2 csv=$3 block=$4 period=$5 t_min=$6 t_max=$7 reason=$8

fail() { printf 'FAIL: %s\n--- output ---\n%s\n' "$1" "$out"; [ -f "$csv" ] && { echo "--- tail of $csv ---"; tail -n 3 "$csv" | cut -c1-300; }; exit 1; }

rm -f "$csv"
out=$("$blockflow" run "$diagram" --out "$csv" 2>&1)
code=$?
[ "$code" = 1 ] || fail "expected exit code 1, got $code"

line=$(grep -E "simulation failed at t = [0-9.e+-]+ s in block '[^']+'" <<<"$out" | head -n 1)
[ -n "$line" ] || fail "no 'simulation failed at t = ... s in block '...'' message"
t_fail=$(sed -E "s/.*simulation failed at t = ([0-9.e+-]+) s in block '([^']+)'.*/\1/" <<<"$line")
got_block=$(sed -E "s/.*simulation failed at t = ([0-9.e+-]+) s in block '([^']+)'.*/\2/" <<<"$line")
[ "$got_block" = "$block" ] || fail "expected the failure in block '$block', got '$got_block'"
grep -Eq -- "$reason" <<<"$line" || fail "the message does not say why: no match for '$reason'"
awk -v t="$t_fail" -v lo="$t_min" -v hi="$t_max" 'BEGIN { exit !(t + 0 >= lo + 0 && t + 0 <= hi + 0) }' ||
  fail "the failure time $t_fail is outside [$t_min, $t_max]"

[ -f "$csv" ] || fail "no CSV was written to $csv"
last=$(tail -n 1 "$csv")
case "$last" in
  "# stopped: "*) ;;
  *) fail "the CSV does not end with a '# stopped:' line" ;;
esac
grep -qF -- "at t = $t_fail s in block '$block'" <<<"$last" ||
  fail "the '# stopped:' line does not give the time and block: $last"
grep -Eq -- "$reason" <<<"$last" || fail "the '# stopped:' line does not say why: $last"

# Rows: complete, on the logging grid, and up to the last hit before t_fail.
check=$(awk -F, -v period="$period" -v t_fail="$t_fail" '
  NR == 1 { if ($1 != "t") { print "the header does not start with t"; bad = 1; exit }
            nf = NF; next }
  /^# stopped: / { stopped = NR; next }
  {
    if (stopped) { print "a line after the # stopped: line"; bad = 1; exit }
    if (NF != nf) { print "row " NR - 1 " has " NF " fields, the header " nf; bad = 1; exit }
    k = rows++
    want = k * period
    if ($1 - want > 1e-9 || want - $1 > 1e-9) { print "row " k " is at t = " $1 ", expected " want; bad = 1; exit }
    t_last = $1 + 0
  }
  END {
    if (bad) exit 1
    if (rows == 0) { print "no rows"; exit 1 }
    # The last hit strictly before the failure: k * period < t_fail, where
    # hits within 1e-12 relative of t_fail count as t_fail itself.
    tol = 1e-12 * (t_fail > 1 ? t_fail : 1)
    k_last = int(t_fail / period)
    if (k_last * period >= t_fail - tol) k_last--
    if ((k_last + 1) * period < t_fail - tol) k_last++
    if (rows != k_last + 1) {
      print rows " rows, expected " k_last + 1 " (t = 0 to " k_last * period " s, the last hit before " t_fail " s)"
      exit 1
    }
    print "ok: " rows " rows, the last at t = " t_last " s, failure at t = " t_fail " s"
  }' "$csv")
status=$?
[ "$status" = 0 ] || fail "$check"
echo "$check"
exit 0
