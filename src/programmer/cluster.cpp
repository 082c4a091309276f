// Cluster support (docs/programmer.md, "Parallel and cluster"). Built with
// EVOPROG_HAVE_MPI (CMake found MPI), the genomes of a batch are spread over
// the ranks and their scores gathered on every rank; without it, one rank.
#include "evoprog/programmer/cluster.hpp"

#ifdef EVOPROG_HAVE_MPI
#define OMPI_SKIP_MPICXX 1  // the C interface only
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <fmt/format.h>

#include <cstdlib>
#include <exception>
#include <limits>

#include "evoprog/core/error.hpp"
#endif

namespace evoprog {

#ifdef EVOPROG_HAVE_MPI

namespace {

bool g_we_initialised = false;  // MPI_Init was called by cluster_init (so cluster_finalize ends it)

/// True when an MPI launcher started this process: Open MPI's mpirun, a PMIx
/// or PMI launcher (Open MPI 5, MPICH's hydra, Slurm's srun). A process
/// started alone would be an MPI singleton, rank 0 of 1: it skips MPI_Init,
/// which costs about half a second (every evoprog command calls cluster_init).
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

void check_mpi(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING] = {};
  int len = 0;
  MPI_Error_string(rc, text, &len);
  throw Error(fmt::format("{} failed: {}", what, std::string(text, static_cast<std::size_t>(len))));
}

/// A GenomeScore as doubles and back: all fields round-trip exactly
/// (evaluations and runs are integers far below 2^53).
constexpr int kScoreDoubles = 8;
void pack(const GenomeScore& s, double* d) {
  d[0] = s.fitness, d[1] = s.raw_fitness, d[2] = s.time_s, d[3] = s.success, d[4] = s.violation;
  d[5] = static_cast<double>(s.evaluations), d[6] = static_cast<double>(s.runs), d[7] = s.f_ep;
}
GenomeScore unpack(const double* d) {
  GenomeScore s;
  s.fitness = d[0], s.raw_fitness = d[1], s.time_s = d[2], s.success = d[3], s.violation = d[4];
  s.evaluations = static_cast<long>(d[5]), s.runs = static_cast<int>(d[6]), s.f_ep = d[7];
  return s;
}

/// Rank r scores the genomes i with i mod size = r (with its own threads);
/// MPI_Allgatherv then gives every rank all scores, in index order. Every rank
/// must call evaluate() and agree() at the same points with the same inputs
/// (the outer GA does: it is deterministic given the scores).
class MpiEvaluator final : public GenomeEvaluator {
 public:
  MpiEvaluator(std::unique_ptr<GenomeEvaluator> local, int rank, int size)
      : local_(std::move(local)), rank_(rank), size_(size) {}

  using GenomeEvaluator::evaluate;
  void evaluate(const std::vector<std::uint64_t>& g, const std::vector<std::uint64_t>& seeds, int repeats,
                std::vector<GenomeScore>& out) override {
    const std::size_t n = g.size(), size = static_cast<std::size_t>(size_);
    if (n * kScoreDoubles > static_cast<std::size_t>(std::numeric_limits<int>::max()))
      throw Error(fmt::format("a batch of {} genomes is too large for one MPI gather", n));
    auto share = [&](std::size_t r) { return r < n ? (n - r + size - 1) / size : std::size_t{0}; };
    std::vector<std::uint64_t> mine, my_seeds;
    for (std::size_t i = static_cast<std::size_t>(rank_); i < n; i += size) {
      mine.push_back(g[i]);
      my_seeds.push_back(seeds.at(i));
    }
    std::vector<GenomeScore> scored;
    // An error on one rank must not leave the others waiting in the gather:
    // the ranks agree on it first, and every rank throws.
    std::exception_ptr error;
    try {
      if (!mine.empty()) local_->evaluate(mine, my_seeds, repeats, scored);
    } catch (...) {
      error = std::current_exception();
    }
    if (agree(error != nullptr)) {
      if (error) std::rethrow_exception(error);
      throw Error("scoring genomes failed on another rank of the cluster");
    }
    std::vector<double> send(mine.size() * kScoreDoubles);
    for (std::size_t j = 0; j < mine.size(); ++j) pack(scored.at(j), &send[j * kScoreDoubles]);
    std::vector<int> counts(size), displs(size);
    int at = 0;
    for (std::size_t r = 0; r < size; ++r) {
      counts[r] = static_cast<int>(share(r) * kScoreDoubles);
      displs[r] = at;
      at += counts[r];
    }
    std::vector<double> recv(n * kScoreDoubles);
    check_mpi(MPI_Allgatherv(send.data(), static_cast<int>(send.size()), MPI_DOUBLE, recv.data(), counts.data(),
                             displs.data(), MPI_DOUBLE, MPI_COMM_WORLD),
              "MPI_Allgatherv");
    // Rank r's j-th score belongs to genome r + j·size.
    out.assign(n, GenomeScore{});
    for (std::size_t r = 0; r < size; ++r)
      for (std::size_t j = 0; j < share(r); ++j)
        out[r + j * size] = unpack(&recv[static_cast<std::size_t>(displs[r]) + j * kScoreDoubles]);
  }

  void set_cancel(const std::atomic<bool>* flag) override {
    cancel_ = flag;
    local_->set_cancel(flag);
  }

  bool agree(bool local_flag) override {
    int mine = local_flag ? 1 : 0, any = 0;
    check_mpi(MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD), "MPI_Allreduce");
    return any != 0;
  }

  std::string name() const override { return fmt::format("mpi ({} ranks, {} each)", size_, local_->name()); }
  /// Every rank must set the same rates at the same point (as evaluate()).
  void set_model_rates(const ModelRates& rates) override { local_->set_model_rates(rates); }

 private:
  std::unique_ptr<GenomeEvaluator> local_;
  int rank_, size_;
};

}  // namespace

ClusterContext cluster_init(int& argc, char**& argv) {
  int initialised = 0, finalised = 0;
  MPI_Initialized(&initialised);
  MPI_Finalized(&finalised);
  if (finalised) return {};  // MPI cannot start twice in one process: run as one rank
  if (!initialised) {
    if (!launched_by_mpi()) return {};
    // Only the main thread calls MPI; the threads of a rank only score genomes.
    int provided = 0;
    check_mpi(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    g_we_initialised = true;
  }
  ClusterContext ctx;
  check_mpi(MPI_Comm_rank(MPI_COMM_WORLD, &ctx.rank), "MPI_Comm_rank");
  check_mpi(MPI_Comm_size(MPI_COMM_WORLD, &ctx.size), "MPI_Comm_size");
  ctx.mpi = true;
  return ctx;
}

void cluster_finalize(const ClusterContext& ctx) {
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (ctx.mpi && g_we_initialised && !finalised) MPI_Finalize();
  g_we_initialised = false;
}

bool cluster_has_mpi() { return true; }

std::unique_ptr<GenomeEvaluator> make_cluster_evaluator(std::vector<std::shared_ptr<const CostModel>> missions,
                                                        ProgrammerOptions opt, int threads, const ClusterContext& ctx) {
  auto local = make_thread_evaluator(std::move(missions), opt, threads);
  if (!ctx.mpi || ctx.size <= 1) return local;
  return std::make_unique<MpiEvaluator>(std::move(local), ctx.rank, ctx.size);
}

#else  // one rank

ClusterContext cluster_init(int&, char**&) { return {}; }
void cluster_finalize(const ClusterContext&) {}
bool cluster_has_mpi() { return false; }

std::unique_ptr<GenomeEvaluator> make_cluster_evaluator(std::vector<std::shared_ptr<const CostModel>> missions,
                                                        ProgrammerOptions opt, int threads, const ClusterContext&) {
  return make_thread_evaluator(std::move(missions), opt, threads);
}

#endif

}  // namespace evoprog
