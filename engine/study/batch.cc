#include "blockflow/engine/study/batch.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "blockflow/engine/diagnostics.h"
#include "blockflow/engine/interrupt.h"
#include "blockflow/engine/signal_ref.h"

namespace blockflow {

ParameterRef FindParameterRef(const Diagram& diagram, const std::string& name) {
  std::string why;
  const std::optional<SignalRef> parsed = ParseSignalRef(name, &why);
  if (!parsed) throw std::invalid_argument(why);
  ParameterRef ref;
  ref.name = name;
  ref.index = parsed->index;
  ref.block = diagram.FindBlock(parsed->block);
  if (ref.block < 0) throw std::invalid_argument("no block '" + parsed->block + "'");
  const Block& b = diagram.block(ref.block);
  ref.param = b.FindParameter(parsed->port);
  if (ref.param < 0) {
    std::vector<std::string> names;
    for (int p = 0; p < b.num_parameters(); ++p) names.push_back(b.parameter(p).name);
    throw std::invalid_argument("block '" + b.name() + "' keeps no parameter '" + parsed->port +
                                "' in its context (it has: " + JoinNames(names) + ")");
  }
  const int n = static_cast<int>(b.parameter(ref.param).value.size());
  if (ref.index >= n)
    throw std::invalid_argument("'" + name + "': " + b.name() + "." + b.parameter(ref.param).name +
                                " has " + std::to_string(n) + " entries");
  return ref;
}

const ValueRule& RuleOf(const Diagram& diagram, const ParameterRef& ref) {
  return diagram.block(ref.block).parameter(ref.param).rule;
}

void SetParameter(Context& context, const ParameterRef& ref, double value) {
  if (ref.index >= 0) context.SetParameterElement(ref.block, ref.param, ref.index, value);
  else context.SetParameter(ref.block, ref.param, std::span<const double>(&value, 1));
}

void DeclareTunable(const Diagram& diagram, const ParameterRef& ref, SimulationOptions& options) {
  if (ref.block < 0 || ref.param < 0) return;
  const Block& b = diagram.block(ref.block);
  options.tunable_parameters.emplace_back(b.name(), b.parameter(ref.param).name);
}

std::uint32_t SeedForRun(std::uint64_t batch_seed, std::uint64_t index) {
  // SplitMix64 of a combination of both, folded to 32 bits.
  std::uint64_t z = batch_seed * 0x9E3779B97F4A7C15ull + index + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<std::uint32_t>(z ^ (z >> 32));
}

BatchRunner::BatchRunner(const Diagram& diagram, Options options)
    : diagram_(diagram), options_(std::move(options)) {
  options_.simulation.Validate();
  threads_ = options_.threads > 0 ? options_.threads
                                  : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

std::vector<RunOutcome> BatchRunner::Run(size_t begin, size_t end, const Setup& setup,
                                         const Measure& measure, const Progress& progress) const {
  if (end < begin) throw std::invalid_argument("a run range ends before it begins");
  const InterruptibleScope interruptible;  // Ctrl-C stops handing out runs
  const size_t total = end - begin;
  std::vector<RunOutcome> results(total);
  std::atomic<size_t> next{0}, done{0};
  std::mutex mutex;
  std::condition_variable finished;
  const int workers = static_cast<int>(std::min<size_t>(threads_, std::max<size_t>(total, 1)));
  const auto start = std::chrono::steady_clock::now();

  std::atomic<int> working{workers};
  auto work = [&]() {
    // Everything a run changes belongs to this worker.
    Simulator sim(diagram_, options_.simulation);
    const long expected = static_cast<long>(options_.simulation.t_end / 0.001) + 16;
    MemorySink sink(options_.log.empty() ? 0 : static_cast<size_t>(std::min(expected, 1L << 20)));
    sim.SetLog(options_.log, &sink);
    for (size_t i = next++; i < total; i = next++) {
      const size_t index = begin + i;
      RunOutcome& out = results[i];
      if (InterruptSignal() != 0) {
        out.interrupted = true;
        out.failure = "not run: interrupted";
      } else try {
        sim.context().ResetParameters();
        if (setup) setup(index, sim.context());
        sim.Run();
        out.values = measure ? measure(index, sink) : std::vector<double>{};
        out.ok = true;
        for (double v : out.values) {
          if (!std::isfinite(v)) {
            out.ok = false;
            out.failure = "a measured value is not finite";
          }
        }
      } catch (const Interrupted& e) {
        out.ok = false;
        out.interrupted = true;
        out.failure = e.what();
      } catch (const std::exception& e) {
        out.ok = false;
        out.failure = e.what();
      }
      if (++done == total) {
        std::lock_guard<std::mutex> lock(mutex);
        finished.notify_all();
      }
    }
    if (--working == 0) {
      std::lock_guard<std::mutex> lock(mutex);
      finished.notify_all();
    }
  };

  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work);
  if (progress) {
    // The calling thread reports; the workers compute.
    pool.emplace_back(work);
    std::unique_lock<std::mutex> lock(mutex);
    size_t reported = SIZE_MAX;  // the count of the last report
    auto report = [&] {
      BatchProgress p{done.load(), total,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
      reported = p.done;
      lock.unlock();
      progress(p);
      lock.lock();
    };
    while (done.load() < total && working.load() > 0) {
      finished.wait_for(lock, std::chrono::duration<double>(options_.progress_interval));
      report();
    }
    // The end is reported too when the workers stopped (an interrupt)
    // before this thread first looked, or after its last report.
    if (reported != done.load()) report();
  } else {
    work();
  }
  for (std::thread& t : pool) t.join();
  if (progress && total == 0) progress({0, 0, 0.0});
  return results;
}

BatchRunner::Progress StderrProgress(const std::string& label, std::function<double()> best) {
  const bool tty = isatty(fileno(stderr));
  auto last = std::make_shared<double>(-1e9);
  return [=](const BatchProgress& p) {
    const bool end = p.done == p.total;
    if (!tty && !end && p.seconds - *last < 5.0) return;
    *last = p.seconds;
    const double rate = p.seconds > 0 ? p.done / p.seconds : 0.0;
    const double left = rate > 0 ? (p.total - p.done) / rate : 0.0;
    char best_text[64] = "";
    if (best) {
      const double b = best();
      if (std::isfinite(b)) std::snprintf(best_text, sizeof best_text, ", best %.6g", b);
    }
    if (tty) {
      const int width = 28;
      const int filled = p.total ? static_cast<int>(width * p.done / p.total) : width;
      std::fprintf(stderr, "\r%s [%s%s] %zu/%zu runs, %.1f runs/s%s, %.0f s left   ", label.c_str(),
                   std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), p.done,
                   p.total, rate, best_text, left);
      if (end) std::fputc('\n', stderr);
    } else {
      std::fprintf(stderr, "%s: %zu/%zu runs, %.1f runs/s%s, %.0f s left\n", label.c_str(), p.done,
                   p.total, rate, best_text, left);
    }
    std::fflush(stderr);
  };
}

}  // namespace blockflow
