#!/usr/bin/env bash
# signal_study.sh SIGNAL CODE SECONDS STDERR_REGEX FILE FILE_REGEX -- COMMAND...
# Starts COMMAND (a long sweep, tune or test), sends it SIGNAL after
# SECONDS, and fails unless it exits with CODE, prints one line on stderr
# matching STDERR_REGEX, and leaves FILE with a line matching FILE_REGEX.
set -u
signal=$1 code=$2 seconds=$3 stderr_regex=$4 file=$5 file_regex=$6
shift 7
rm -f "$file"
err=$(mktemp)
trap 'rm -f "$err"' EXIT
"$@" > /dev/null 2> "$err" &
pid=$!
sleep "$seconds"
kill -s "$signal" "$pid"
wait "$pid"
got=$?
status=0
[ "$got" = "$code" ] || { echo "expected exit code $code, got $got"; status=1; }
grep -v '^loading plugin' "$err" | grep -Eq -- "$stderr_regex" || { echo "stderr does not match: $stderr_regex"; status=1; }
[ "$(grep -c . "$err")" = 1 ] || { echo "stderr is not one line"; status=1; }
[ -f "$file" ] && grep -Eq -- "$file_regex" "$file" || { echo "$file does not match: $file_regex"; status=1; }
if [ "$status" != 0 ]; then echo "--- stderr ---"; cat "$err"; echo "--- $file ---"; tail -n 5 "$file" 2>/dev/null; fi
exit $status
