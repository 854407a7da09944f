#!/usr/bin/env bash
# run_markdown.sh BUILD_DIR SOURCE_DIR DOC.md [PREFIX]
# Runs the commands of a page of the docs, as a reader would, in a fresh
# directory that holds the repository's files (symbolic links to SOURCE_DIR)
# and build/ (a link to BUILD_DIR), so that `build/bin/blockflow` is the
# build's program and every output lands in the fresh directory.
#
# The page becomes one bash script, run with -e from that directory:
#   - a ```sh block is its commands; with PREFIX, only the commands that
#     start with it (with their continuation lines), e.g. build/bin/blockflow;
#   - a ```yaml block whose preceding line ends with "`PATH`:" is written to
#     PATH (relative to where the script has cd'd), as the reader saves it
#     (not with PREFIX), and never into the source tree;
#   - a ```sh block right after a line "<!-- docs test: skip (why) -->" is
#     not run.
# KEEP_PAGE=FILE keeps the commands' output in FILE and their out/ in
# FILE.out, to read what a page does.
# Fails on the first command that fails, printing the script's trace.
set -u
build=$(cd "$1" && pwd) src=$(cd "$2" && pwd) doc=$3 prefix=${4:-}
work=$(mktemp -d)
trap '[ -n "${KEEP_PAGE:-}" ] && { cp "$work/.page.log" "$KEEP_PAGE"; cp -r "$work/out" "$KEEP_PAGE.out"; }; rm -rf "$work"' EXIT
for entry in "$src"/* "$src"/.[!.]*; do
  name=$(basename "$entry")
  case "$name" in build|build-*|out|.git) continue ;; esac
  [ -e "$entry" ] && ln -s "$entry" "$work/$name"
done
ln -s "$build" "$work/build"

awk -v prefix="$prefix" '
  # A fence may be indented (a block inside a list item).
  { line = $0; sub(/^[ \t]+/, "", line) }
  # A block right after "<!-- docs test: skip (why) -->" is not run (a
  # command too long for a test); the page says what it costs instead.
  !inblock && line ~ /^```sh[ \t]*$/ { inblock = "sh"; cont = 0; skip = (last ~ /^<!-- docs test: skip/); next }
  !inblock && line ~ /^```yaml[ \t]*$/ {
    # Written only when the line before names the file, and never with
    # PREFIX (a page of which only some commands run).
    inblock = "yaml"; path = ""
    if (prefix == "" && match(last, /`[^`]+`:[ \t]*$/)) { path = substr(last, RSTART + 1); sub(/`:[ \t]*$/, "", path) }
    # A page writes only its own files: never through the links into the
    # source tree.
    if (path != "") {
      printf "case \"$(realpath -m %s)\" in \"$BLOCKFLOW_SOURCE\"/*) echo \"%s is in the source tree\"; exit 1 ;; esac\n", path, path
      printf "mkdir -p \"$(dirname %s)\"\ncat > %s <<'"'"'BLOCKFLOW_EOF'"'"'\n", path, path
    }
    next
  }
  inblock && line ~ /^```[ \t]*$/ {
    if (inblock == "yaml" && path != "") print "BLOCKFLOW_EOF"
    inblock = ""; next
  }
  inblock == "yaml" { if (path != "") print; next }
  inblock == "sh" {
    if (skip) next
    if (prefix == "") { print; next }
    if (cont || index(line, prefix) == 1) { print line; cont = (line ~ /\\[ \t]*$/); if (!cont) print "" }
    next
  }
  { if (line != "") last = line }
' "$doc" > "$work/.page.sh"

if [ ! -s "$work/.page.sh" ]; then echo "no commands in $doc"; exit 1; fi
cd "$work"
export PATH="$build/bin:$PATH" BLOCKFLOW_SOURCE="$(cd "$src" && pwd -P)"
if ! bash -e -x .page.sh > .page.log 2>&1; then
  echo "a command of $doc failed:"
  cat .page.log
  exit 1
fi
echo "every command of $doc ran ($(grep -c '^+ ' .page.log) commands)"
