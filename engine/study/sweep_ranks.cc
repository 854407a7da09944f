#include "blockflow/engine/study/sweep_ranks.h"

#include <algorithm>
#include <chrono>
#include <mutex>
#include <thread>

#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/files.h"
#include "blockflow/engine/interrupt.h"

namespace blockflow {
namespace {

// The messages (after CheckSameInputs, tags 1 and 2): a rank's first
// request (its threads), rank 0's answer to it or to a chunk's results
// (the next chunk, empty when there is no more), and a chunk's results.
enum Tag : int { kReady = 5, kWork = 6, kResult = 7 };

int ThreadsOfRank(int threads, const StudyTransport& t) {
  if (threads > 0) return threads;
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  return std::max(1, cores / std::max(1, t.local_size()));
}

std::string PackChunk(size_t a, size_t b) { return MessageWriter().U64(a).U64(b).bytes(); }

// A run's log, for rank 0 to save: its index, columns, times, values.
void PackLog(MessageWriter& w, size_t index, const MemorySink& log) {
  w.U64(index).U64(log.columns().size());
  for (const std::string& c : log.columns()) w.Text(c);
  w.U64(log.num_rows());
  for (double t : log.times()) w.F64(t);
  for (double v : log.values()) w.F64(v);
}

// Rebuilds a log PackLog wrote; its index.
size_t UnpackLog(MessageReader& r, MemorySink& log, size_t max_values) {
  const size_t index = r.U64(), columns = r.U64();
  if (columns > max_values) throw std::runtime_error("a rank sent a log of too many columns");
  std::vector<std::string> names(columns);
  for (std::string& c : names) c = r.Text();
  const size_t rows = r.U64();
  if (rows > max_values || (columns > 0 && rows > max_values / columns))
    throw std::runtime_error("a rank sent a log longer than its message");
  std::vector<double> times(rows), values(rows * columns);
  for (double& t : times) t = r.F64();
  for (double& v : values) v = r.F64();
  log.Begin(names);
  for (size_t i = 0; i < rows; ++i) log.Record(times[i], values.data() + i * columns, static_cast<int>(columns));
  log.Finish("");
  return index;
}

// What rank 0 keeps: the outcome and which runs have a result.
class Results {
 public:
  Results(SweepOutcome& outcome, size_t begin) : outcome_(outcome), begin_(begin), have_(outcome.runs.size(), 0) {}

  void Store(size_t a, std::vector<RunOutcome> results) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (size_t i = 0; i < results.size(); ++i) {
      have_[a - begin_ + i] = !results[i].interrupted;
      outcome_.runs[a - begin_ + i].outcome = std::move(results[i]);
    }
    ++version_;
  }
  // A chunk's results; its runs' logs saved through `session`.
  void Store(const std::string& bytes, SweepSession& session) {
    MessageReader r(bytes);
    std::vector<RunOutcome> results;
    const size_t a = UnpackOutcomes(r.Text(), results);
    const size_t logs = r.U64();
    for (size_t k = 0; k < logs; ++k) {
      MemorySink log;
      const size_t index = UnpackLog(r, log, bytes.size() / 8);
      if (index < begin_ || index - begin_ >= have_.size()) throw std::runtime_error("a rank sent a log of no run");
      session.SaveLog(index, log);
    }
    if (a < begin_ || results.size() > have_.size() || a - begin_ > have_.size() - results.size())
      throw std::runtime_error("a rank sent the results of runs this sweep does not have");
    Store(a, std::move(results));
  }
  // The runs that have no result (never handed out, or handed to a rank
  // that stopped) are neither results nor failures: interrupted.
  void MarkUnfinished() {
    std::lock_guard<std::mutex> lock(mutex_);
    for (size_t i = 0; i < have_.size(); ++i)
      if (!have_[i]) outcome_.runs[i].outcome.interrupted = true;
  }
  // The finished runs so far, as a summary in progress; false when nothing
  // changed since `seen`.
  bool Snapshot(long& seen, SweepOutcome& out) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (version_ == seen) return false;
    seen = version_;
    out.parameter_columns = outcome_.parameter_columns;
    out.metric_names = outcome_.metric_names;
    out.planned = outcome_.planned;
    out.runs.clear();
    for (size_t i = 0; i < have_.size(); ++i)
      if (have_[i]) out.runs.push_back(outcome_.runs[i]);
    out.in_progress = "running, " + std::to_string(out.runs.size()) + " of " + std::to_string(out.planned) +
                      " runs finished (the MPI sweep's summary in progress)";
    return true;
  }

 private:
  SweepOutcome& outcome_;
  size_t begin_;
  std::vector<char> have_;
  long version_ = 0;
  std::mutex mutex_;
};

// Hands out chunks of [next, end), to any thread.
class Dispatcher {
 public:
  Dispatcher(size_t begin, size_t end, int ranks) : next_(begin), end_(end), ranks_(ranks) {}
  std::pair<size_t, size_t> Take(int threads) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopped_ || InterruptSignal() != 0) return {end_, end_};
    const size_t a = next_;
    next_ += ChunkSize(end_ - next_, ranks_, threads);
    return {a, next_};
  }
  void Stop() {
    std::lock_guard<std::mutex> lock(mutex_);
    stopped_ = true;
  }

 private:
  size_t next_, end_;
  int ranks_;
  bool stopped_ = false;
  std::mutex mutex_;
};

SweepOutcome RunWorker(SweepSession& session, StudyTransport& t, const RankSweepOptions& options) {
  const int threads = ThreadsOfRank(options.threads, t);
  // The runs' logs go to rank 0 with the chunk's results.
  MessageWriter logs;
  size_t log_count = 0;
  if (!options.runs_dir.empty())
    session.SetLogHandler([&](size_t index, const MemorySink& log) {
      PackLog(logs, index, log);
      ++log_count;
    });
  t.Send(0, kReady, MessageWriter().U64(static_cast<std::uint64_t>(threads)).bytes());
  StudyMessage m;
  // Rank 0 answers every message; after a request to stop, one that has
  // said nothing for 10 s is gone.
  while (ReceiveUnlessStopped(t, m, 10.0)) {
    if (m.tag != kWork) continue;
    MessageReader r(m.bytes);
    const size_t a = r.U64(), b = r.U64();
    if (a == b) break;
    const std::string outcomes = PackOutcomes(a, session.Run(a, b, threads));
    MessageWriter message;
    message.Text(outcomes).U64(log_count);
    std::string bytes = message.bytes() + logs.bytes();
    logs = MessageWriter();
    log_count = 0;
    t.Send(0, kResult, bytes);
  }
  return SweepOutcome{};
}

SweepOutcome RunRankZero(SweepSession& session, StudyTransport& t, size_t begin, size_t end,
                         const RankSweepOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const int workers = t.size() - 1;
  // Every rank's first request: its threads.
  std::vector<int> threads_of(t.size(), 1);
  StudyMessage m;
  for (int ready = 0; ready < workers; ++ready) {
    // mpirun stops every rank when one ends before it is ready.
    ReceiveTagged(t, kReady, m, 0.0);
    threads_of[m.from] = static_cast<int>(std::clamp<std::uint64_t>(MessageReader(m.bytes).U64(), 1, 4096));
  }
  SweepOutcome& outcome = session.outcome();
  Results results(outcome, begin);
  Dispatcher dispatcher(begin, end, t.size());
  for (int rank = 1; rank < t.size(); ++rank) {
    const auto [a, b] = dispatcher.Take(threads_of[rank]);
    t.Send(rank, kWork, PackChunk(a, b));
  }
  // Rank 0's own share, on a thread of its own; this one talks to the ranks.
  const int threads = ThreadsOfRank(options.threads, t);
  std::exception_ptr local_error;
  bool local_done = false;
  std::mutex local_mutex;
  std::thread local([&] {
    try {
      for (;;) {
        const auto [a, b] = dispatcher.Take(threads);
        if (a == b) break;
        results.Store(a, session.Run(a, b, threads));
      }
    } catch (...) {
      local_error = std::current_exception();
      dispatcher.Stop();
    }
    std::lock_guard<std::mutex> lock(local_mutex);
    local_done = true;
  });
  int active = workers;
  long seen = 0;
  auto last_checkpoint = std::chrono::steady_clock::now();
  SweepOutcome snapshot;
  auto checkpoint = [&] {
    if (options.checkpoint.empty() || !results.Snapshot(seen, snapshot)) return;
    try {
      WriteSweepSummary(snapshot, options.checkpoint, options.checkpoint_format);
    } catch (const WriteError&) {
      // The final write reports it.
    }
  };
  // After a request to stop (mpirun sends one to every rank when a rank
  // dies, and kills them soon after), results in flight have a moment to
  // come; then rank 0 keeps what it has.
  std::chrono::steady_clock::time_point stop_at{};
  for (;;) {
    bool done;
    {
      std::lock_guard<std::mutex> lock(local_mutex);
      done = local_done;
    }
    if (active == 0 && done) break;
    if (InterruptSignal() != 0) {
      const auto now = std::chrono::steady_clock::now();
      if (stop_at == std::chrono::steady_clock::time_point{}) {
        checkpoint();  // first of all: the rank may be killed any moment now
        stop_at = now + std::chrono::milliseconds(200);
      }
      if (now >= stop_at && done) break;
    }
    if (t.Receive(0.05, m) && m.tag == kResult) {
      results.Store(m.bytes, session);
      const auto [a, b] = dispatcher.Take(threads_of[m.from]);
      t.Send(m.from, kWork, PackChunk(a, b));
      if (a == b) --active;
    }
    if (std::chrono::steady_clock::now() - last_checkpoint >= std::chrono::seconds(1)) {
      checkpoint();
      last_checkpoint = std::chrono::steady_clock::now();
    }
  }
  local.join();
  if (local_error) std::rethrow_exception(local_error);
  results.MarkUnfinished();
  session.Finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  // The summary, whole, before anything else is said.
  if (!options.checkpoint.empty()) WriteSweepSummary(outcome, options.checkpoint, options.checkpoint_format);
  return std::move(outcome);
}

}  // namespace

size_t ChunkSize(size_t remaining, int ranks, int threads) {
  const size_t t = static_cast<size_t>(std::max(1, threads));
  const size_t n = 2 * static_cast<size_t>(std::max(1, ranks));
  const size_t guided = (remaining + n - 1) / n;
  return std::min(remaining, std::clamp(guided, t, 64 * t));
}

SweepOutcome RunSweepOnRanks(const SweepSpec& spec, const BlockRegistry& registry, StudyTransport& transport,
                             size_t begin, size_t end, const RankSweepOptions& options) {
  end = std::min(end, spec.runs);
  SweepSession session(spec, registry, begin, end, options.runs_dir, options.runs_format);
  if (transport.rank() != 0) return RunWorker(session, transport, options);
  return RunRankZero(session, transport, begin, end, options);
}

}  // namespace blockflow
