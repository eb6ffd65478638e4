#include "explore/learn/cluster.h"

#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "explore/core/parallel.h"

#ifdef EXPLORE_WITH_MPI
#include <mpi.h>
#endif

namespace explore {

namespace {
int g_rank = 0, g_size = 1;
bool g_mpi = false;  // joined an MPI job
}  // namespace

bool Cluster::mpi_built() {
#ifdef EXPLORE_WITH_MPI
  return true;
#else
  return false;
#endif
}

void Cluster::init(int& argc, char**& argv) {
#ifdef EXPLORE_WITH_MPI
  // Only under mpirun (Open MPI or a PMIx launcher): a plain run stays a single process without
  // paying for MPI's start-up.
  if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") || std::getenv("PMI_RANK")) {
    MPI_Init(&argc, &argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &g_size);
    g_mpi = true;
  }
#else
  (void)argc;
  (void)argv;
#endif
}

void Cluster::finalize() {
#ifdef EXPLORE_WITH_MPI
  if (g_mpi) MPI_Finalize();
  g_mpi = false;
#endif
}

void Cluster::abort(int status) {
#ifdef EXPLORE_WITH_MPI
  if (g_mpi && g_size > 1) MPI_Abort(MPI_COMM_WORLD, status);
#endif
  std::exit(status);
}

int Cluster::rank() { return g_rank; }
int Cluster::size() { return g_size; }

std::vector<std::string> Cluster::map_all(std::size_t n, int threads,
                                          const std::function<std::string(std::size_t)>& unit,
                                          const std::function<void(std::size_t)>& done) {
  const auto K = static_cast<std::size_t>(g_size), me = static_cast<std::size_t>(g_rank);
  std::vector<std::size_t> mine;
  for (std::size_t j = me; j < n; j += K) mine.push_back(j);
  std::vector<std::string> local(mine.size());
  try {
    parallel_for(
        mine.size(), threads, [&](std::size_t k) { local[k] = unit(mine[k]); }, done);
  } catch (const std::exception& e) {
    if (K == 1) throw;
    // The other ranks would wait for this one's results forever: report and end the whole job.
    std::fprintf(stderr, "error: rank %zu of %zu: %s\n", me, K, e.what());
    std::fflush(stderr);
    abort(2);
  }
  std::vector<std::string> all(n);
  if (K == 1) {
    for (std::size_t k = 0; k < mine.size(); ++k) all[mine[k]] = std::move(local[k]);
    return all;
  }
#ifdef EXPLORE_WITH_MPI
  // Pack this rank's results as (length, bytes)*, exchange the pack sizes, then the packs.
  std::string pack;
  for (const auto& s : local) {
    const std::uint64_t len = s.size();
    pack.append(reinterpret_cast<const char*>(&len), sizeof len);
    pack += s;
  }
  if (pack.size() > static_cast<std::size_t>(INT32_MAX))
    throw std::runtime_error("cluster: a rank's results exceed 2 GiB");
  const int my_size = static_cast<int>(pack.size());
  std::vector<int> sizes(K), offsets(K);
  MPI_Allgather(&my_size, 1, MPI_INT, sizes.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::size_t total = 0;
  for (std::size_t r = 0; r < K; ++r) {
    offsets[r] = static_cast<int>(total);
    total += static_cast<std::size_t>(sizes[r]);
  }
  if (total > static_cast<std::size_t>(INT32_MAX)) throw std::runtime_error("cluster: gathered results exceed 2 GiB");
  std::string everything(total, '\0');
  MPI_Allgatherv(pack.data(), my_size, MPI_BYTE, everything.data(), sizes.data(), offsets.data(), MPI_BYTE,
                 MPI_COMM_WORLD);
  for (std::size_t r = 0; r < K; ++r) {
    std::size_t pos = static_cast<std::size_t>(offsets[r]);
    for (std::size_t j = r; j < n; j += K) {
      std::uint64_t len;
      std::memcpy(&len, everything.data() + pos, sizeof len);
      pos += sizeof len;
      all[j] = everything.substr(pos, len);
      pos += len;
    }
  }
#endif
  return all;
}

}  // namespace explore
