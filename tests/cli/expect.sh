#!/usr/bin/env bash
# expect.sh CODE REGEX [REGEX...] -- COMMAND [ARGS...]
# Runs COMMAND, and fails unless it exits with CODE and its output
# (stdout and stderr together) matches every REGEX (grep -E).
set -u
code="$1"; shift
patterns=()
while [ "$#" -gt 0 ] && [ "$1" != "--" ]; do patterns+=("$1"); shift; done
shift
out=$("$@" 2>&1)
got=$?
status=0
if [ "$got" != "$code" ]; then
  echo "expected exit code $code, got $got"; status=1
fi
for p in "${patterns[@]}"; do
  if ! grep -Eq -- "$p" <<<"$out"; then echo "output does not match: $p"; status=1; fi
done
if [ "$status" != 0 ]; then printf '%s\n--- output ---\n%s\n' "command: $*" "$out"; fi
exit $status
