// The MPI process group (compiled when CMake finds MPI). Only the main thread calls MPI
// (MPI_THREAD_FUNNELED): OpenMP threads inside a rank never communicate.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "ppo/dist.h"

namespace sa::ppo {

namespace {

bool LaunchedByMpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

void FinalizeMpi() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

class MpiDist final : public Dist {
 public:
  MpiDist() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    std::atexit(FinalizeMpi);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    // A failed collective (a peer that died) ends the job instead of returning garbage.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_ARE_FATAL);
    counts_.resize(size_);
    displs_.resize(size_);
    rcounts_.resize(size_);
    rdispls_.resize(size_);
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  std::string Describe() const override {
    char v[MPI_MAX_LIBRARY_VERSION_STRING];
    int n = 0;
    MPI_Get_library_version(v, &n);
    std::string s(v, static_cast<size_t>(n));
    s = s.substr(0, s.find_first_of(",\n"));
    return "MPI, " + std::to_string(size_) + " ranks (" + s + ")";
  }

  void AllgatherItems(const double* mine, int n_items, int item_len, double* all) override {
    for (int q = 0; q < size_; ++q) {
      const Block b = BlockOf(n_items, q, size_);
      counts_[q] = b.size() * item_len;
      displs_[q] = b.lo * item_len;
    }
    MPI_Allgatherv(mine, counts_[rank_], MPI_DOUBLE, all, counts_.data(), displs_.data(),
                   MPI_DOUBLE, MPI_COMM_WORLD);
  }

  void SumItemsInOrder(const double* mine, int n_items, int len, double* out) override {
    // 1. Reduce-scatter by segments: rank q owns segment BlockOf(len, q) of the vector and
    //    receives that segment of every item, from every rank in rank order = item order.
    const Block items = BlockOf(n_items, rank_, size_);
    const Block seg = BlockOf(len, rank_, size_);
    send_.resize(size_t(items.size()) * len);
    size_t at = 0;
    for (int q = 0; q < size_; ++q) {
      const Block sq = BlockOf(len, q, size_);
      counts_[q] = items.size() * sq.size();
      displs_[q] = static_cast<int>(at);
      for (int j = 0; j < items.size(); ++j) {
        std::memcpy(&send_[at], mine + size_t(j) * len + sq.lo, sizeof(double) * sq.size());
        at += sq.size();
      }
      const Block iq = BlockOf(n_items, q, size_);
      rcounts_[q] = iq.size() * seg.size();
      rdispls_[q] = iq.lo * seg.size();
    }
    recv_.resize(size_t(n_items) * seg.size());
    MPI_Alltoallv(send_.data(), counts_.data(), displs_.data(), MPI_DOUBLE, recv_.data(),
                  rcounts_.data(), rdispls_.data(), MPI_DOUBLE, MPI_COMM_WORLD);
    // 2. The segment's sum in item order, exactly as the single process sums whole vectors.
    double* o = out + seg.lo;
    if (seg.size() > 0) std::memcpy(o, recv_.data(), sizeof(double) * seg.size());
    for (int k = 1; k < n_items; ++k) {
      const double* x = &recv_[size_t(k) * seg.size()];
      for (int i = 0; i < seg.size(); ++i) o[i] += x[i];
    }
    // 3. Every rank gets every segment.
    for (int q = 0; q < size_; ++q) {
      const Block sq = BlockOf(len, q, size_);
      counts_[q] = sq.size();
      displs_[q] = sq.lo;
    }
    MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, out, counts_.data(), displs_.data(),
                   MPI_DOUBLE, MPI_COMM_WORLD);
  }

  std::vector<std::string> AllgatherStrings(const std::string& mine) override {
    long long n = static_cast<long long>(mine.size());
    std::vector<long long> sizes(size_);
    MPI_Allgather(&n, 1, MPI_LONG_LONG, sizes.data(), 1, MPI_LONG_LONG, MPI_COMM_WORLD);
    long long total = 0;
    for (int q = 0; q < size_; ++q) {
      counts_[q] = static_cast<int>(sizes[q]);
      displs_[q] = static_cast<int>(total);
      total += sizes[q];
    }
    std::string all(static_cast<size_t>(total), '\0');
    MPI_Allgatherv(mine.data(), static_cast<int>(n), MPI_CHAR, all.data(), counts_.data(),
                   displs_.data(), MPI_CHAR, MPI_COMM_WORLD);
    std::vector<std::string> out;
    for (int q = 0; q < size_; ++q) out.push_back(all.substr(displs_[q], sizes[q]));
    return out;
  }

  void Broadcast(std::string* s) override {
    long long n = static_cast<long long>(s->size());
    MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
    s->resize(static_cast<size_t>(n));
    // In pieces: MPI counts are int; a checkpoint may exceed 2 GiB in principle.
    const long long piece = 1 << 30;
    for (long long off = 0; off < n; off += piece)
      MPI_Bcast(s->data() + off, static_cast<int>(std::min(piece, n - off)), MPI_CHAR, 0,
                MPI_COMM_WORLD);
  }

  bool AnyTrue(bool flag) override {
    int in = flag ? 1 : 0, out = 0;
    MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
    return out != 0;
  }

  void IdleBarrier() override {
    MPI_Request request;
    MPI_Ibarrier(MPI_COMM_WORLD, &request);
    for (int done = 0;;) {
      MPI_Test(&request, &done, MPI_STATUS_IGNORE);
      if (done) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }

  [[noreturn]] void Abort(int code) override {
    std::fflush(stdout);
    std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, code);
    std::_Exit(code);
  }

 private:
  int rank_ = 0, size_ = 1;
  std::vector<int> counts_, displs_, rcounts_, rdispls_;
  std::vector<double> send_, recv_;
};

}  // namespace

Dist* MpiWorldIfLaunched() {
  if (!LaunchedByMpi()) return nullptr;
  static MpiDist world;
  return &world;
}

}  // namespace sa::ppo
