#!/usr/bin/env bash
# check_citations.sh SOURCE_DIR: fails when a file of the repository cites
# a file outside it (the repository explains itself, in docs/).
set -u
cd "$1"
found=$(grep -rnI --exclude-dir=.git --exclude-dir='build*' --exclude-dir=out -e '\.\./shared' -e 'MODEL\.md' -e 'FORMAT\.md' \
        engine blocks solvers python diagrams tests examples bench docs cmake README.md CMakeLists.txt Makefile .ci 2>/dev/null |
        grep -v '^tests/layout/check_citations.sh')
if [ -n "$found" ]; then echo "citations of files outside the repository:"; echo "$found"; exit 1; fi
echo "every citation is of the repository's own files"
