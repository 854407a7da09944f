#!/usr/bin/env bash
# run_keeps_csv.sh EXPECT CSV CODE REGEX... -- COMMAND...
# Puts a known log at CSV, runs `EXPECT ARGS...` (tests/cli/expect.sh: a
# `blockflow run ... --out CSV` on a bad diagram, with its exit code and
# patterns), and fails if that fails or if CSV was changed: bad input is
# refused before anything is written, so an earlier log is never lost.
set -u
expect=$1 csv=$2
shift 2
mkdir -p "$(dirname "$csv")"
printf 't,x.y[0]\n0,1\n0.5,2\n' > "$csv"
before=$(cat "$csv")
"$expect" "$@"
status=$?
if [ "$(cat "$csv" 2>/dev/null)" != "$before" ]; then
  echo "the run changed $csv, which held an earlier log"
  status=1
fi
exit $status
