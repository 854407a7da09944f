#!/usr/bin/env bash
# check_function_length.sh SOURCE_DIR: fails when a function outside the
# tests is longer than 150 lines (a long function gets named phases).
set -u
cd "$1"
status=0
for f in $(find engine blocks solvers examples bench python -name '*.cc' -not -path '*/build*'); do
  awk -v file="$f" '
    # A definition starts at column 0 (not a comment, a brace or a
    # preprocessor line) and ends at the first "}" in column 0.
    /^[^ \t#\/}]/ && !/;[ \t]*$/ && !/^(namespace|using|template|extern)/ { if (start == 0) { start = NR; name = $0 } }
    /^}/ { if (start > 0) { if (NR - start + 1 > 150) { printf "%s:%d: %d lines: %s\n", file, start, NR - start + 1, name; bad = 1 } start = 0 } }
    END { exit bad }' "$f" || status=1
done
[ $status = 0 ] && echo "no function over 150 lines"
exit $status
