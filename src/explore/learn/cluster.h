#pragma once
// Processes that share the work: the MPI ranks of `mpirun -np K explore ...`, or just this process.
// Work is a list of independent units (an instance to evaluate, a state to label); unit j runs on rank
// j mod K, on that rank's thread pool, and every rank gets every unit's result back in unit order. So
// the results, and everything computed from them, are the same for any K and any thread count.
// MPI is optional: without it (or without mpirun) there is one rank.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace explore {

class Cluster {
 public:
  /// Joins the MPI job if the process was started by mpirun (and explore was built with MPI);
  /// otherwise a cluster of one. Call once, first thing in main.
  static void init(int& argc, char**& argv);
  /// Leaves the MPI job (no-op without MPI). Call before returning from main.
  static void finalize();
  /// Ends every rank at once after a failure on this one (MPI_Abort), so no rank waits forever.
  [[noreturn]] static void abort(int status);

  static int rank();
  static int size();
  static bool root() { return rank() == 0; }
  /// True if explore was built with MPI support.
  static bool mpi_built();

  /// Runs unit(j) for every j in [0, n) that belongs to this rank (j mod size == rank), `threads` at a
  /// time, and returns all n results, in unit order, on every rank. `done(k)` is called on this rank
  /// after each of its own units finishes, with the count finished here so far.
  static std::vector<std::string> map_all(std::size_t n, int threads,
                                          const std::function<std::string(std::size_t)>& unit,
                                          const std::function<void(std::size_t)>& done = {});
};

}  // namespace explore
