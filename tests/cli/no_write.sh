#!/usr/bin/env bash
# no_write.sh COMMAND... : runs COMMAND with its standard output on
# /dev/full, and succeeds only if COMMAND fails and says it could not write.
out=$("$@" 2>&1 > /dev/full)
status=$?
if [ "$status" = 0 ]; then echo "exit code 0 with standard output on /dev/full"; echo "$out"; exit 1; fi
if ! grep -q "could not write standard output" <<<"$out"; then echo "no 'could not write': $out"; exit 1; fi
exit 0
