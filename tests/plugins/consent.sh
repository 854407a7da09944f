#!/usr/bin/env bash
# consent.sh MARKER CODE REGEX -- COMMAND... : runs COMMAND (tests/cli/
# expect.sh with CODE and REGEX) with $BLOCKFLOW_TEST_MARKER set, and fails
# if the marker plugin was loaded (its file exists) when CODE is 2, or not
# loaded when CODE is 0.
set -u
marker=$1 code=$2 regex=$3
shift 4
rm -f "$marker"
BLOCKFLOW_TEST_MARKER=$marker "$(dirname "$0")/../cli/expect.sh" "$code" "$regex" -- "$@" || exit 1
if [ "$code" = 0 ] && [ ! -f "$marker" ]; then echo "the plugin was not loaded"; exit 1; fi
if [ "$code" != 0 ] && [ -f "$marker" ]; then echo "the plugin was loaded (its code ran) without consent"; exit 1; fi
exit 0
