// The trainer's process group: one process (the default) or the ranks of an MPI job
// (`mpirun -np N skillagent train ...`). The trainer calls only these few collectives, so it has no
// MPI code of its own, and every collective keeps the single-process arithmetic: data are
// exchanged, never summed by MPI, and every sum is taken on the receiving side in a fixed order
// (env order, shard order). That is why a run is bit-identical for every split of the same env
// count and shard count into ranks x threads (docs/training.md, "MPI").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sa::ppo {

/// The half-open block [lo, hi) of `n` items that rank `rank` of `size` owns: contiguous blocks
/// in rank order, sizes differing by at most one (n * r / size .. n * (r + 1) / size).
struct Block {
  int lo = 0, hi = 0;
  int size() const { return hi - lo; }
};
Block BlockOf(int n, int rank, int size);

class Dist {
 public:
  virtual ~Dist() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  bool root() const { return rank() == 0; }
  /// "single process" or "MPI (Open MPI ...)" for logs and run.json.
  virtual std::string Describe() const = 0;

  /// Items of `item_len` doubles, item k owned by the rank whose BlockOf(n_items) holds k; `mine`
  /// holds this rank's items in order. On return `all` (n_items * item_len) holds every item on
  /// every rank.
  virtual void AllgatherItems(const double* mine, int n_items, int item_len, double* all) = 0;

  /// The elementwise sum of `n_items` vectors of `len` doubles in item order,
  /// out = ((x_0 + x_1) + x_2) + ..., items distributed as in AllgatherItems (`mine` holds this
  /// rank's items, possibly none). Every rank receives the sum. (The MPI version is a
  /// reduce-scatter by segments followed by an allgather: each rank sums one segment of the vector
  /// over all items in item order, so the bytes per rank stay ~2 len whatever the rank count.)
  virtual void SumItemsInOrder(const double* mine, int n_items, int len, double* out) = 0;

  /// Byte strings, one per rank, gathered on every rank in rank order.
  virtual std::vector<std::string> AllgatherStrings(const std::string& mine) = 0;
  /// Rank 0's string to every rank.
  virtual void Broadcast(std::string* s) = 0;
  /// True on every rank when `flag` is true on any rank (the stop request after an iteration).
  virtual bool AnyTrue(bool flag) = 0;
  /// Waits until every rank arrives here, sleeping rather than spinning (a rank that finished
  /// its sweep jobs must not take the CPU from a rank still training on the same node).
  virtual void IdleBarrier() = 0;
  /// Ends the whole job with `code` (after a message); no return. Alone: std::exit(code).
  [[noreturn]] virtual void Abort(int code) = 0;
};

/// The process's group: MPI_COMM_WORLD when the build has MPI (SA_HAVE_MPI) and the process was
/// started by an MPI launcher (mpirun sets OMPI_COMM_WORLD_SIZE / PMIX_RANK / PMI_RANK); otherwise
/// a single process. MPI is initialised on the first call and finalised at exit.
Dist& World();
/// A single process group (tests, and the jobs of a sweep, which each run alone on one rank).
Dist& SingleProcess();
/// Whether this build has MPI support (for messages and for skipping the MPI tests).
bool BuiltWithMpi();

}  // namespace sa::ppo
