#!/usr/bin/env bash
# plot_hostile.sh CLI CSV : plots the columns of CSV whose names would run
# commands in gnuplot or a shell (backquotes, $( ), system()), with a title
# of several lines that tries the same, in an empty directory; fails unless
# the plot is written and no marker file appears.
set -u
cli=$1 csv=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$cli" plot "$csv" --signal 'a.y[0]' --signal '`touch MARK1`' --signal '$(touch MARK2)' \
  --signal 'system("touch MARK3")' --signal "it's \"q\"" \
  --title $'two\nlines `touch MARK4` system("touch MARK5")' --label "\$(touch MARK6)'" --out plot.png
status=$?
[ "$status" = 0 ] || { echo "plot failed with $status"; exit 1; }
[ -s plot.png ] || { echo "no plot.png"; exit 1; }
marks=$(ls | grep MARK)
[ -z "$marks" ] || { echo "commands ran: $marks"; exit 1; }
echo "plotted, nothing ran"
