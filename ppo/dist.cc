#include "ppo/dist.h"

#include <cstdlib>
#include <cstring>

namespace sa::ppo {

#ifdef SA_HAVE_MPI
Dist* MpiWorldIfLaunched();  // ppo/dist_mpi.cc: nullptr unless started by an MPI launcher
#endif

Block BlockOf(int n, int rank, int size) {
  Block b;
  b.lo = static_cast<int>(int64_t{n} * rank / size);
  b.hi = static_cast<int>(int64_t{n} * (rank + 1) / size);
  return b;
}

namespace {

class SingleDist final : public Dist {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  std::string Describe() const override { return "single process"; }
  void AllgatherItems(const double* mine, int n_items, int item_len, double* all) override {
    if (all != mine) std::memcpy(all, mine, sizeof(double) * size_t(n_items) * size_t(item_len));
  }
  void SumItemsInOrder(const double* mine, int n_items, int len, double* out) override {
    // out = x_0, then out += x_k in item order (as the learner's shard reduction always did).
    std::memcpy(out, mine, sizeof(double) * size_t(len));
    for (int k = 1; k < n_items; ++k) {
      const double* x = mine + size_t(k) * size_t(len);
      for (int i = 0; i < len; ++i) out[i] += x[i];
    }
  }
  std::vector<std::string> AllgatherStrings(const std::string& mine) override { return {mine}; }
  void Broadcast(std::string*) override {}
  bool AnyTrue(bool flag) override { return flag; }
  void IdleBarrier() override {}
  [[noreturn]] void Abort(int code) override { std::exit(code); }
};

}  // namespace

Dist& SingleProcess() {
  static SingleDist single;
  return single;
}

Dist& World() {
#ifdef SA_HAVE_MPI
  static Dist* world = MpiWorldIfLaunched();
  if (world) return *world;
#endif
  return SingleProcess();
}

bool BuiltWithMpi() {
#ifdef SA_HAVE_MPI
  return true;
#else
  return false;
#endif
}

}  // namespace sa::ppo
