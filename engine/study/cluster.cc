#include "blockflow/engine/study/cluster.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "blockflow/engine/files.h"
#include "blockflow/engine/interrupt.h"

namespace blockflow {

bool StartedByMpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (const char* v = std::getenv(name); v && *v) return true;
  return false;
}

std::unique_ptr<StudyTransport> OpenMpiTransport(int* argc, char*** argv) {
  // The module lies beside the engine's library.
  Dl_info self{};
  if (!::dladdr(reinterpret_cast<void*>(&OpenMpiTransport), &self) || !self.dli_fname)
    throw std::runtime_error("cannot find the engine's library, beside which the MPI module lies");
  const std::string module =
      (std::filesystem::path(self.dli_fname).parent_path() / "libblockflow_mpi.so").string();
  if (!std::filesystem::exists(module))
    throw std::runtime_error("this blockflow was built without MPI (no " + module +
                             "; Debian: apt-get install libopenmpi-dev, then rebuild)");
  void* handle = ::dlopen(module.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (!handle) {
    const char* why = ::dlerror();
    throw std::runtime_error("cannot load the MPI module " + module + ": " + (why ? why : "dlopen failed"));
  }
  using Version = int (*)();
  using Open = StudyTransport* (*)(int*, char***, char*, size_t);
  auto version = reinterpret_cast<Version>(::dlsym(handle, "blockflow_mpi_abi_version"));
  auto open = reinterpret_cast<Open>(::dlsym(handle, "blockflow_mpi_open"));
  if (!version || !open || version() != BLOCKFLOW_MPI_ABI_VERSION)
    throw std::runtime_error("the MPI module " + module + " is not this engine's");
  char error[512] = {0};
  StudyTransport* transport = open(argc, argv, error, sizeof error);
  if (!transport) throw std::runtime_error(std::string("MPI could not start: ") + error);
  // The module stays loaded for the process's life (MPI cannot start twice).
  return std::unique_ptr<StudyTransport>(transport);
}

std::uint64_t HashFiles(const std::vector<std::string>& files) {
  std::uint64_t h = 14695981039346656037ull;
  auto mix = [&h](std::string_view bytes) {
    for (unsigned char c : bytes) {
      h ^= c;
      h *= 1099511628211ull;
    }
  };
  mix(std::to_string(files.size()));
  for (const std::string& f : files) {
    const FileText text = ReadRegularFile(f, size_t{1} << 30);
    mix(text.ok() ? text.text : "unreadable " + f);
    mix("\x1f");
  }
  return h;
}

MessageWriter& MessageWriter::U64(std::uint64_t v) {
  for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  return *this;
}

MessageWriter& MessageWriter::F64(double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return U64(bits);
}

MessageWriter& MessageWriter::Text(std::string_view s) {
  U64(s.size());
  bytes_.append(s);
  return *this;
}

std::uint64_t MessageReader::U64() {
  if (bytes_.size() - pos_ < 8) throw std::runtime_error("a message between ranks ended early");
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[pos_ + i])) << (8 * i);
  pos_ += 8;
  return v;
}

double MessageReader::F64() {
  const std::uint64_t bits = U64();
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

std::string MessageReader::Text() {
  const std::uint64_t n = U64();
  if (n > bytes_.size() - pos_) throw std::runtime_error("a message between ranks ended early");
  std::string s(bytes_.substr(pos_, n));
  pos_ += n;
  return s;
}

namespace {
enum Tag : int { kHash = 1, kVerdict = 2, kShare = 3, kAll = 4 };
// Values one outcome may carry (its measures).
constexpr std::uint64_t kMaxValues = 1 << 20;
}  // namespace

bool ReceiveUnlessStopped(StudyTransport& t, StudyMessage& message, double patience) {
  constexpr double kPoll = 0.1;  // seconds
  for (double silent = 0.0;;) {
    if (t.Receive(kPoll, message)) return true;
    if (InterruptSignal() != 0 && (silent += kPoll) >= patience) return false;
  }
}

void ReceiveTagged(StudyTransport& t, int tag, StudyMessage& m, double patience) {
  do {
    if (!ReceiveUnlessStopped(t, m, patience)) throw Interrupted(0.0, InterruptSignal());
  } while (m.tag != tag);
}

void CheckSameInputs(StudyTransport& t, std::uint64_t hash, const std::string& file) {
  StudyMessage m;
  if (t.rank() != 0) {
    t.Send(0, kHash, MessageWriter().U64(hash).bytes());
    ReceiveTagged(t, kVerdict, m, 10.0);
    if (!m.bytes.empty()) throw RanksDisagree(ErrorKind::kBadValue, SourceLoc{file}, m.bytes);
    return;
  }
  std::vector<int> differ;
  for (int got = 0; got < t.size() - 1; ++got) {
    // mpirun stops every rank when one ends before it said its hash.
    ReceiveTagged(t, kHash, m, 0.0);
    if (MessageReader(m.bytes).U64() != hash) differ.push_back(m.from);
  }
  std::string verdict;
  if (!differ.empty()) {
    std::sort(differ.begin(), differ.end());
    std::string ranks;
    for (int rank : differ) ranks += (ranks.empty() ? "" : ", ") + std::to_string(rank);
    verdict = "rank" + std::string(differ.size() > 1 ? "s " : " ") + ranks +
              " read other contents of the study's files (the study file, its diagram, its overlays, its subsystems) than "
              "rank 0: every rank must see the same files; nothing was run";
  }
  for (int rank = 1; rank < t.size(); ++rank) t.Send(rank, kVerdict, verdict);
  if (!verdict.empty()) throw RanksDisagree(ErrorKind::kBadValue, SourceLoc{file}, verdict);
}

std::string PackOutcomes(size_t first, const std::vector<RunOutcome>& outcomes) {
  MessageWriter w;
  w.U64(first).U64(outcomes.size());
  for (const RunOutcome& r : outcomes) {
    w.U64((r.ok ? 1 : 0) | (r.interrupted ? 2 : 0)).Text(r.failure).U64(r.values.size());
    for (double v : r.values) w.F64(v);
  }
  return w.bytes();
}

size_t UnpackOutcomes(std::string_view bytes, std::vector<RunOutcome>& outcomes) {
  MessageReader r(bytes);
  const size_t first = r.U64(), n = r.U64();
  if (n > bytes.size()) throw std::runtime_error("a message between ranks holds more outcomes than bytes");
  outcomes.assign(n, RunOutcome{});
  for (RunOutcome& o : outcomes) {
    const std::uint64_t flags = r.U64();
    o.ok = flags & 1;
    o.interrupted = flags & 2;
    o.failure = r.Text();
    const std::uint64_t m = r.U64();
    if (m > kMaxValues) throw std::runtime_error("a message between ranks holds an outcome of too many values");
    for (std::uint64_t k = 0; k < m; ++k) o.values.push_back(r.F64());
  }
  return first;
}

std::vector<RunOutcome> RunOnRanks(StudyTransport& t, const BatchRunner& runner, size_t n,
                                   const BatchRunner::Setup& setup, const BatchRunner::Measure& measure,
                                   const BatchRunner::Progress& progress) {
  const size_t ranks = static_cast<size_t>(t.size()), me = static_cast<size_t>(t.rank());
  auto share = [&](size_t r) { return std::pair<size_t, size_t>{r * n / ranks, (r + 1) * n / ranks}; };
  const auto [a, b] = share(me);
  std::vector<RunOutcome> mine = runner.Run(a, b, setup, measure, me == 0 ? progress : nullptr);
  StudyMessage m;
  std::vector<RunOutcome> part;
  // A rank gone silent after a request to stop: its runs are interrupted.
  auto interrupted = [](std::vector<RunOutcome>& outcomes, size_t count) {
    outcomes.assign(count, RunOutcome{});
    for (RunOutcome& o : outcomes) o.interrupted = true;
  };
  if (me != 0) {
    t.Send(0, kShare, PackOutcomes(a, mine));
    try {
      ReceiveTagged(t, kAll, m, 10.0);
    } catch (const Interrupted&) {
      interrupted(part, n);
      return part;
    }
    UnpackOutcomes(m.bytes, part);
    if (part.size() != n) throw std::runtime_error("rank 0 sent the outcomes of another batch");
    return part;
  }
  std::vector<RunOutcome> all(n);
  std::vector<char> have(ranks, 0);
  have[0] = 1;
  std::move(mine.begin(), mine.end(), all.begin());
  for (size_t got = 1; got < ranks;) {
    if (!ReceiveUnlessStopped(t, m, 0.2)) {
      for (size_t r = 1; r < ranks; ++r)
        if (!have[r]) {
          interrupted(part, share(r).second - share(r).first);
          std::move(part.begin(), part.end(), all.begin() + static_cast<std::ptrdiff_t>(share(r).first));
        }
      return all;  // the others are stopping too: none waits for the whole
    }
    if (m.tag != kShare || have[static_cast<size_t>(m.from)]) continue;
    have[static_cast<size_t>(m.from)] = 1;
    const size_t first = UnpackOutcomes(m.bytes, part);
    const auto [ra, rb] = share(static_cast<size_t>(m.from));
    if (first != ra || part.size() != rb - ra) throw std::runtime_error("a rank sent the outcomes of another share");
    std::move(part.begin(), part.end(), all.begin() + static_cast<std::ptrdiff_t>(first));
    ++got;
  }
  const std::string packed = PackOutcomes(0, all);
  for (int r = 1; r < t.size(); ++r) t.Send(r, kAll, packed);
  return all;
}

}  // namespace blockflow
