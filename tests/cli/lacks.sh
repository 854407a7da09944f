#!/usr/bin/env bash
# lacks.sh REGEX -- COMMAND [ARGS...]
# Runs COMMAND, passes its output (stdout and stderr together) and exit code
# through, but exits 99 if a line of the output matches REGEX (grep -E):
# for tests/cli/expect.sh, which checks what the output holds, to check what
# it must not ("wrote" after a failed write).
set -u
pattern="$1"; shift
[ "$1" = "--" ] && shift
out=$("$@" 2>&1)
got=$?
printf '%s\n' "$out"
if grep -Eq -- "$pattern" <<<"$out"; then
  echo "lacks.sh: the output must not match: $pattern"
  exit 99
fi
exit $got
