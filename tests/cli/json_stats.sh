#!/usr/bin/env bash
# run --stats json on a diagram whose name holds quotes, a backslash and
# control characters: the name comes out escaped, as one valid JSON line.
set -euo pipefail
cli=$1 here=$2 out=$3
line=$("$cli" run "$here/hostile_name.yaml" --out "$out/hostile_stats.csv" --stats json)
[[ $(printf '%s\n' "$line" | wc -l) == 1 ]]
grep -qF '"diagram": "a \"quote\" \\ `touch MARK1`' <<<"$line"
grep -qF '\u0001\u001b[31m end", "t_end": 10' <<<"$line"
# No raw control character is left in it.
! LC_ALL=C grep -q $'[\x01-\x1f]' <<<"$line"
