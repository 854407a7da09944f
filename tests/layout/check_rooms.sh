#!/usr/bin/env bash
# check_rooms.sh SOURCE_DIR: fails when an include runs against the rooms of
# docs/layout.md (a room may include only the rooms it lists).
set -u
cd "$1"
status=0
# room, then the prefixes it may include (besides itself, std and deps).
check() {
  local room=$1; shift
  local allowed="$*"
  while IFS= read -r line; do
    file=${line%%:*}
    inc=$(sed -E 's/.*#include "blockflow\/([^"]+)".*/\1/' <<<"$line")
    ok=0
    for a in $allowed; do [[ $inc == $a* ]] && ok=1; done
    if [ $ok = 0 ]; then echo "$file includes $inc, which $room may not (docs/layout.md)"; status=1; fi
  done < <(grep -Hn '#include "blockflow/' $(find "$room" -maxdepth 1 -name '*.h' -o -maxdepth 1 -name '*.cc'))
}
# engine/ itself: only engine/*.h (not its sub-rooms) and solvers/.
core_headers=$(cd engine && ls *.h | sed 's|^|engine/|')
check engine $core_headers solvers/
check engine/load engine/load/ $core_headers solvers/
check engine/logs engine/logs/ $core_headers
check engine/study engine/study/ engine/load/ engine/logs/ $core_headers solvers/
check engine/tools engine/tools/ engine/study/ engine/load/ engine/logs/ $core_headers solvers/
check engine/cli engine/ solvers/
# The MPI module implements the transport of engine/study/cluster.h, no more.
check engine/mpi engine/study/cluster.h
check solvers solvers/ engine/constraint.h
# The Python module's bindings: the engine's public rooms and the blocks.
check python/src python/src/ engine/ blocks/ solvers/
for family in blocks/*/; do
  [ "$family" = blocks/kernels/ ] && continue
  check "${family%/}" blocks/ $core_headers solvers/
done
# Kernels are copied into generated files: the standard library and other
# kernels only.
check blocks/kernels blocks/kernels/
[ $status = 0 ] && echo "every include keeps to the rooms"
exit $status
