// Studies across processes (docs/cluster.md#mpi): how the ranks of a study
// started by mpirun talk to one another.
//
// The engine does not link MPI: a process started by mpirun (or given
// --mpi) loads the MPI module, libblockflow_mpi.so beside the engine's
// library (engine/mpi/), which implements StudyTransport over MPI's
// point-to-point messages. Without mpirun nothing is loaded, and a program
// without the module runs on one machine as before.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/study/batch.h"

namespace blockflow {

// A message between ranks: bytes with a tag.
struct StudyMessage {
  int from = -1;
  int tag = 0;
  std::string bytes;
};

class StudyTransport {
 public:
  virtual ~StudyTransport() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // How many ranks run on this rank's machine (for the threads each uses).
  virtual int local_size() const = 0;
  virtual void Send(int to, int tag, std::string_view bytes) = 0;
  // The next message from any rank, waiting at most `seconds`; false when
  // none came in that time.
  virtual bool Receive(double seconds, StudyMessage& message) = 0;
  // Ends every rank of the job with `code` (a rank that cannot go on).
  [[noreturn]] virtual void Abort(int code) = 0;
};

// The version of what the module and the engine share: StudyTransport's
// layout and the entry point's signature.
#define BLOCKFLOW_MPI_ABI_VERSION 1

// True when the process was started by an MPI launcher (mpirun, mpiexec,
// srun with PMI): OpenMPI's, PMI's or PMIx's variables are set.
bool StartedByMpi();

// Loads the MPI module and initialises MPI. Throws std::runtime_error
// saying why it cannot (no module in this build: "built without MPI").
std::unique_ptr<StudyTransport> OpenMpiTransport(int* argc, char*** argv);

// A 64-bit FNV-1a hash of the files' contents (and their count), to check
// that every rank read the same study; a file that cannot be read hashes
// as its name.
std::uint64_t HashFiles(const std::vector<std::string>& files);

// The next message, waited for as long as it takes; but after a request to
// stop (mpirun sends one to every rank when one dies, and kills them soon
// after), false once `patience` seconds pass without one: the sender is
// gone.
bool ReceiveUnlessStopped(StudyTransport& t, StudyMessage& message, double patience);
// The next message of `tag`, dropping others; throws Interrupted where
// ReceiveUnlessStopped gives up.
void ReceiveTagged(StudyTransport& t, int tag, StudyMessage& message, double patience);

// The refusal of ranks that read other files than rank 0 (CheckSameInputs).
class RanksDisagree : public InputError {
 public:
  using InputError::InputError;
};

// Every rank's hash of the files it read (HashFiles), compared on rank 0,
// which tells every rank the verdict: when one differs, every rank throws
// RanksDisagree (on rank 0 naming the ranks, citing `file`), before any
// run. Tags 1 and 2 of the transport.
void CheckSameInputs(StudyTransport& t, std::uint64_t hash, const std::string& file);

// Runs [0, n) of a batch that every rank makes alike (a cycle of a tune):
// rank r runs its share [r n / N, (r + 1) n / N) on `runner`, and every rank
// returns every outcome, in index order, the same bits as runner.Run(0, n).
// `progress` is called on rank 0 only. After a request to stop, the runs of
// a rank that stays silent (0.2 s for rank 0, which then answers no one;
// 10 s for the others, waiting for rank 0) are interrupted. Tags 3 and 4.
std::vector<RunOutcome> RunOnRanks(StudyTransport& t, const BatchRunner& runner, size_t n,
                                   const BatchRunner::Setup& setup, const BatchRunner::Measure& measure,
                                   const BatchRunner::Progress& progress = nullptr);

// Outcomes in a message: runs first .. first + outcomes.size() - 1.
std::string PackOutcomes(size_t first, const std::vector<RunOutcome>& outcomes);
// Reads what PackOutcomes wrote into `outcomes`; returns first. Throws
// std::runtime_error for a message that is not one.
size_t UnpackOutcomes(std::string_view bytes, std::vector<RunOutcome>& outcomes);

// Little-endian packing of the messages' fields.
class MessageWriter {
 public:
  MessageWriter& U64(std::uint64_t v);
  MessageWriter& F64(double v);
  MessageWriter& Text(std::string_view s);
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

// Reads what MessageWriter wrote; throws std::runtime_error past the end.
class MessageReader {
 public:
  explicit MessageReader(std::string_view bytes) : bytes_(bytes) {}
  std::uint64_t U64();
  double F64();
  std::string Text();
  bool done() const { return pos_ == bytes_.size(); }

 private:
  std::string_view bytes_;
  size_t pos_ = 0;
};

}  // namespace blockflow
