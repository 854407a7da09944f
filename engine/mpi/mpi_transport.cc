// The MPI module (engine/study/cluster.h): StudyTransport over MPI's
// point-to-point messages, built into libblockflow_mpi.so when CMake finds
// MPI, and loaded by the engine only in a process that mpirun started.
//
// Only the thread that opened it calls MPI (MPI_THREAD_FUNNELED): the
// worker threads of a rank's batch never do.
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "blockflow/engine/study/cluster.h"

namespace blockflow {
namespace {

class MpiTransport final : public StudyTransport {
 public:
  MpiTransport() {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    MPI_Comm local;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &local);
    MPI_Comm_size(local, &local_size_);
    MPI_Comm_free(&local);
  }
  ~MpiTransport() override { MPI_Finalize(); }

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  int local_size() const override { return local_size_; }

  void Send(int to, int tag, std::string_view bytes) override {
    MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
  }

  bool Receive(double seconds, StudyMessage& message) override {
    // Polled, so that the caller sees an interrupt and keeps its time.
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (;;) {
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
      if (flag) {
        int count = 0;
        MPI_Get_count(&status, MPI_BYTE, &count);
        message.bytes.resize(static_cast<size_t>(count));
        message.from = status.MPI_SOURCE;
        message.tag = status.MPI_TAG;
        MPI_Recv(message.bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE);
        return true;
      }
      if (std::chrono::steady_clock::now() >= until) return false;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }

  [[noreturn]] void Abort(int code) override {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::_Exit(code);
  }

 private:
  int rank_ = 0, size_ = 1, local_size_ = 1;
};

}  // namespace
}  // namespace blockflow

extern "C" {

__attribute__((visibility("default"))) int blockflow_mpi_abi_version() { return BLOCKFLOW_MPI_ABI_VERSION; }

__attribute__((visibility("default"))) blockflow::StudyTransport* blockflow_mpi_open(int* argc, char*** argv,
                                                                                     char* error, size_t size) {
  int provided = 0;
  if (MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
    std::snprintf(error, size, "MPI_Init_thread failed");
    return nullptr;
  }
  if (provided < MPI_THREAD_FUNNELED) {
    std::snprintf(error, size, "this MPI does not let one thread of a threaded process call it");
    MPI_Finalize();
    return nullptr;
  }
  return new blockflow::MpiTransport();
}

}  // extern "C"
