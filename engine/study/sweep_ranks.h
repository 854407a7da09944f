// A sweep shared by the ranks of an MPI job (docs/cluster.md#mpi):
// `mpirun -np N blockflow sweep SPEC`.
//
// Every rank loads the sweep (the same files: each sends rank 0 a hash of
// what it read, and a rank that read other contents is refused before any
// run). Rank 0 hands out run indices in chunks, on request: a rank asks for
// work when it starts and with each chunk's results, so that a slow chunk
// never idles the others. A chunk is ceil(R / (2 N)) of the R runs not yet
// handed out, at least the asking rank's threads and at most 64 of them a
// thread (guided self-scheduling: large chunks first, shrinking to one
// run a thread at the end, so that the ranks finish together). Rank 0 runs
// chunks too, on a thread of its own, and keeps every result as it
// arrives; it rewrites the summary (`checkpoint`) at most once a second
// with the runs finished so far and a `# stopped: running` line, so that a
// job that dies keeps them, and writes it whole at the end (throwing
// WriteError): the same bytes as one process running every run, whatever
// N and the threads per rank.
// A request to stop (SIGINT, SIGTERM: what mpirun sends every rank when
// one dies or the job is cancelled) ends the handing out; the ranks' runs
// in progress are interrupted and the finished ones kept.
#pragma once

#include <cstdint>
#include <string>

#include "blockflow/engine/study/cluster.h"
#include "blockflow/engine/study/sweep.h"

namespace blockflow {

struct RankSweepOptions {
  int threads = 0;         // per rank; 0: the machine's cores shared by its ranks
  // Where the runs' logs go: each rank sends rank 0 the logs of its chunk
  // with its results, and rank 0 writes them as they arrive.
  std::string runs_dir;
  std::string runs_format = "csv";
  // Rank 0: where the summary goes, in progress and at the end ("" none).
  std::string checkpoint;
  std::string checkpoint_format = "csv";
};

// Runs [begin, end) of the sweep over the transport's ranks. On rank 0,
// the outcome of every run; on the others, an outcome with no runs. The
// ranks have checked that they read the same files (CheckSameInputs).
SweepOutcome RunSweepOnRanks(const SweepSpec& spec, const BlockRegistry& registry, StudyTransport& transport,
                             size_t begin, size_t end, const RankSweepOptions& options);

// The size of the next chunk (see above) for a rank of `threads` when
// `remaining` runs are left among `ranks` ranks.
size_t ChunkSize(size_t remaining, int ranks, int threads);

}  // namespace blockflow
