#!/usr/bin/env bash
# never.sh REGEX -- COMMAND [ARGS...]
# Runs COMMAND and prints what it printed (stdout and stderr together); exits
# with COMMAND's code, or 99 when the output matches REGEX (grep -E), so that
# tests/cli/expect.sh can also check what must not be printed.
set -u
pattern="$1"; shift
[ "$1" = "--" ] && shift
out=$("$@" 2>&1)
status=$?
printf '%s\n' "$out"
if grep -Eq -- "$pattern" <<<"$out"; then
  echo "output must not match: $pattern"
  exit 99
fi
exit $status
