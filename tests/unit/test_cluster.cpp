// The cluster evaluator (Open MPI): without mpirun a process is rank 0 of 1
// and the cluster evaluator is the thread evaluator. tests/cli/mpi.sh also runs
// these tests under `mpirun -np 3`, where every rank must get the same scores
// and the same evolved genome as one process, and stop at the same generation.
#include <gtest/gtest.h>

#include "test_helpers.hpp"

#include <cstdlib>
#include <optional>
#include <string>

#include "evoprog/evaluation/paper_cost.hpp"
#include "evoprog/planner/genome.hpp"
#include "evoprog/programmer/cluster.hpp"
#include "evoprog/registry/planners.hpp"
#include "evoprog/scenario/generator.hpp"

namespace evoprog {
namespace {

// MPI starts at most once per process (gtest runs all tests in one), so the
// tests share one context, made on first use and finalised after all tests.
std::optional<ClusterContext>& context_slot() {
  static std::optional<ClusterContext> ctx;
  return ctx;
}
const ClusterContext& context() {
  auto& ctx = context_slot();
  if (!ctx) {
    int argc = 0;
    char** argv = nullptr;
    ctx = cluster_init(argc, argv);
  }
  return *ctx;
}
class ClusterEnvironment : public ::testing::Environment {
 public:
  void TearDown() override {
    if (context_slot()) cluster_finalize(*context_slot());
  }
};
[[maybe_unused]] ::testing::Environment* const kClusterEnvironment =
    ::testing::AddGlobalTestEnvironment(new ClusterEnvironment);

/// The number of processes mpirun started (0 without mpirun).
int launched_ranks() {
  const char* n = std::getenv("OMPI_COMM_WORLD_SIZE");
  return n ? std::atoi(n) : 0;
}

std::vector<std::shared_ptr<const CostModel>> missions() { return testing::default_missions(); }
ProgrammerOptions small() { return testing::small_evolution(6, 7); }

void expect_same(const GenomeScore& a, const GenomeScore& b) { testing::expect_same_score(a, b); }

TEST(Cluster, InitGivesThisProcessItsPlace) {
  const ClusterContext& ctx = context();
  // Without mpirun (or without MPI in the build) a process is rank 0 of 1 and
  // does not start MPI.
  const bool under_mpirun = cluster_has_mpi() && launched_ranks() > 0;
  EXPECT_EQ(ctx.mpi, under_mpirun);
  const int n = under_mpirun ? launched_ranks() : 1;
  EXPECT_EQ(ctx.size, n);
  EXPECT_GE(ctx.rank, 0);
  EXPECT_LT(ctx.rank, ctx.size);
  if (n == 1) {
    EXPECT_EQ(ctx.rank, 0);
  }
  // A second call is harmless: MPI is not started twice.
  int argc = 0;
  char** argv = nullptr;
  const ClusterContext again = cluster_init(argc, argv);
  EXPECT_EQ(again.rank, ctx.rank);
  EXPECT_EQ(again.size, ctx.size);
}

TEST(Cluster, EvaluatorGivesTheThreadEvaluatorsScores) {
  const ClusterContext& ctx = context();
  const ProgrammerOptions o = small();
  auto cluster = make_cluster_evaluator(missions(), o, 2, ctx);
  auto threads = make_thread_evaluator(missions(), o, 2);
  if (ctx.size == 1) {
    EXPECT_EQ(cluster->name(), threads->name());
  }
  // 7 genomes: not a multiple of 3 ranks, so the shares differ in size.
  std::vector<std::uint64_t> g{o.onboard};
  Rng rng(3);
  while (g.size() < 7) g.push_back(rng.next());
  std::vector<GenomeScore> a, b;
  cluster->evaluate(g, o.seed, o.repeats, a);
  threads->evaluate(g, o.seed, o.repeats, b);
  ASSERT_EQ(a.size(), g.size());
  ASSERT_EQ(b.size(), g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    SCOPED_TRACE("genome " + std::to_string(i));
    expect_same(a[i], b[i]);
    EXPECT_GT(a[i].runs, 0);
  }
  // A batch smaller than the number of ranks, and an empty one.
  cluster->evaluate({g[2]}, o.seed, 2, a);
  threads->evaluate({g[2]}, o.seed, 2, b);
  ASSERT_EQ(a.size(), 1u);
  expect_same(a[0], b[0]);
  cluster->evaluate({}, o.seed, 1, a);
  EXPECT_TRUE(a.empty());
}

TEST(Cluster, EvolutionEqualsOneProcess) {
  const ClusterContext& ctx = context();
  const ProgrammerOptions o = small();
  auto cluster = make_cluster_evaluator(missions(), o, 1, ctx);
  auto threads = make_thread_evaluator(missions(), o, 2);
  Programmer pc(o, *cluster), pt(o, *threads);
  pc.run();
  pt.run();
  EXPECT_EQ(pc.best(), pt.best());
  EXPECT_EQ(pc.cluster(), pt.cluster());
  EXPECT_EQ(pc.evaluations(), pt.evaluations());
  expect_same(pc.best_score(), pt.best_score());
  expect_same(pc.rescore(pc.best(), 2), pt.rescore(pt.best(), 2));
  EXPECT_EQ(pc.generation(), 3);
}

TEST(Cluster, AllRanksStopWhenOneRanksBudgetRunsOut) {
  const ClusterContext& ctx = context();
  ProgrammerOptions o = small();
  auto ev = make_cluster_evaluator(missions(), o, 1, ctx);
  EXPECT_TRUE(ev->agree(ctx.rank == 0));
  EXPECT_FALSE(ev->agree(false));
  EXPECT_TRUE(ev->agree(true));
  // Rank 0's budget is gone at once; the others' would last for 50 generations.
  o.generations = 50;
  o.budget_s = ctx.rank == 0 ? 1e-9 : 1e9;
  Programmer p(o, *ev);
  p.run();
  EXPECT_EQ(p.generation(), 0);
}

}  // namespace
}  // namespace evoprog
