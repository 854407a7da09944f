#include "blockflow/engine/study/cluster.h"

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "blockflow/engine/files.h"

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

}  // namespace blockflow
