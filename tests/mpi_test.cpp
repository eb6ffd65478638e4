// The MPI path for real: `mpirun -np K explore eval|train` must give, bit for bit, what one process
// gives; a rank killed mid-training fails the run with a clear message and --resume then finishes it
// with the same model. Skipped, with the reason, when explore was built without MPI or mpirun is absent.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "test_util.h"

namespace {

using explore_test::read_text;
using explore_test::TempDir;
using explore_test::write_text;

const char* kConfig = R"(seed: 7
budget: 150
horizon: 6
nodes: 40
world:
  generator: block_world
  width: 60
  height: 60
sensor:
  range: 20
  rays: 32
eval:
  worlds: 2
  node_sets: 3
  snapshot_steps: [2, 6]
train:
  iterations: 4
  points_per_iteration: 40
  worlds: 2
  node_sets: 3
  validation_worlds: 1
  validation_node_sets: 3
)";

std::string mpirun(int np) {
  // --oversubscribe: more ranks than this machine's 2 cores; --allow-run-as-root: CI runs as root.
  std::string cmd = "mpirun --oversubscribe -np " + std::to_string(np);
  if (geteuid() == 0) cmd += " --allow-run-as-root";
  return cmd + " '" + EXPLORE_BINARY + "'";
}

int run(const std::string& cmd, const std::string& log) {
  const int rc = std::system((cmd + " >'" + log + "' 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

class Mpi : public ::testing::Test {
 protected:
  void SetUp() override {
#ifndef EXPLORE_WITH_MPI
    GTEST_SKIP() << "explore was built without MPI (install libopenmpi-dev and rebuild to run these tests)";
#endif
    if (std::system("command -v mpirun >/dev/null 2>&1") != 0) GTEST_SKIP() << "mpirun is not on PATH (openmpi-bin)";
    write_text(dir.file("c.yaml"), kConfig);
  }
  TempDir dir{"mpi"};
};

TEST_F(Mpi, EvalWithTwoAndThreeRanksMatchesOneProcessBitForBit) {
  const std::string common = " eval --config '" + dir.file("c.yaml") +
                             "' --episodes --set policies=[average_entropy,random,greedy,oracle,hallucinating_oracle] "
                             "--set hallucinating_oracle.pool_size=5";
  ASSERT_EQ(run(std::string("'") + EXPLORE_BINARY + "'" + common + " --threads 2 --out '" + dir.file("one") + "'",
                dir.file("one.log")),
            0)
      << read_text(dir.file("one.log"));
  const auto one = nlohmann::json::parse(read_text(dir.file("one") + "/results.json"));
  for (int np : {2, 3}) {
    const std::string out = dir.file("np" + std::to_string(np));
    ASSERT_EQ(run(mpirun(np) + common + " --threads 1 --out '" + out + "'", out + ".log"), 0)
        << read_text(out + ".log");
    const auto many = nlohmann::json::parse(read_text(out + "/results.json"));
    EXPECT_EQ(one["policies"], many["policies"]) << np << " ranks";
    EXPECT_EQ(read_text(dir.file("one") + "/episodes.jsonl"), read_text(out + "/episodes.jsonl")) << np << " ranks";
    EXPECT_TRUE(std::filesystem::exists(out + "/snapshots_oracle.png"));
    // Only rank 0 prints: one summary line per policy.
    const std::string log = read_text(out + ".log");
    std::size_t count = 0;
    for (std::size_t at = log.find("\noracle "); at != std::string::npos; at = log.find("\noracle ", at + 1)) ++count;
    EXPECT_EQ(count, 1u) << log;
  }
}

TEST_F(Mpi, TrainWithTwoRanksGivesTheSameModelAndDataAsOneProcess) {
  const std::string common = " train --config '" + dir.file("c.yaml") + "'";
  ASSERT_EQ(run(std::string("'") + EXPLORE_BINARY + "'" + common + " --threads 2 --out '" + dir.file("one") + "'",
                dir.file("one.log")),
            0)
      << read_text(dir.file("one.log"));
  ASSERT_EQ(run(mpirun(2) + common + " --threads 1 --out '" + dir.file("two") + "'", dir.file("two.log")), 0)
      << read_text(dir.file("two.log"));
  EXPECT_EQ(read_text(dir.file("one") + "/model.bin"), read_text(dir.file("two") + "/model.bin"));
  EXPECT_EQ(read_text(dir.file("one") + "/dataset.bin"), read_text(dir.file("two") + "/dataset.bin"));
  const auto a = nlohmann::json::parse(read_text(dir.file("one") + "/training.json"));
  const auto b = nlohmann::json::parse(read_text(dir.file("two") + "/training.json"));
  for (std::size_t i = 0; i < a["iterations"].size(); ++i)
    EXPECT_EQ(a["iterations"][i]["validation"], b["iterations"][i]["validation"]) << "iteration " << i + 1;
}

long parent_of(long pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string id, comm, state;
  long ppid = -1;
  stat >> id >> comm >> state >> ppid;
  return ppid;
}

/// The pid of the explore process with MPI rank `rank` that descends from `launcher` (mpirun forks
/// the ranks itself, or through its local daemon), or -1.
pid_t find_rank(pid_t launcher, int rank) {
  const std::string want = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank) + '\0';
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    if (read_text((entry.path() / "comm").string()) != "explore\n") continue;
    if (read_text((entry.path() / "environ").string()).find(want) == std::string::npos) continue;
    long up = std::stol(name);
    for (int depth = 0; depth < 4 && up > 1; ++depth)
      if ((up = parent_of(up)) == launcher) return static_cast<pid_t>(std::stol(name));
  }
  return -1;
}

TEST_F(Mpi, AKilledRankFailsTheRunAndResumeFinishesWithTheSameModel) {
  const std::string cfg = dir.file("c.yaml"), ref = dir.file("ref"), run_dir = dir.file("run");
  const std::string sets = " --set train.iterations=6";
  ASSERT_EQ(run(std::string("'") + EXPLORE_BINARY + "' train --config '" + cfg + "' --out '" + ref + "'" + sets,
                dir.file("ref.log")),
            0);
  const pid_t launcher = fork();
  ASSERT_GE(launcher, 0);
  if (launcher == 0) {
    const std::string cmd = "exec " + mpirun(2) + " train --config '" + cfg + "' --out '" + run_dir + "'" + sets +
                            " --threads 1 >'" + dir.file("killed.log") + "' 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  auto iterations_done = [&] {
    std::ifstream in(run_dir + "/training.json");
    if (!in) return 0;
    try {
      return nlohmann::json::parse(in).value("iterations_done", 0);
    } catch (...) {
      return 0;
    }
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (iterations_done() < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const pid_t victim = find_rank(launcher, 1);
  ASSERT_GT(victim, 0) << "rank 1 not found";
  kill(victim, SIGKILL);
  int status = 0;
  waitpid(launcher, &status, 0);
  const std::string log = read_text(dir.file("killed.log"));
  if (iterations_done() >= 6) GTEST_SKIP() << "the run finished before the kill landed";
  EXPECT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "mpirun must fail when a rank dies:\n" << log;
  EXPECT_NE(log.find("signal 9"), std::string::npos) << "mpirun names the killed rank's signal:\n" << log;
  ASSERT_EQ(run(mpirun(2) + " train --resume '" + run_dir + "'", dir.file("resume.log")), 0)
      << read_text(dir.file("resume.log"));
  EXPECT_EQ(read_text(ref + "/model.bin"), read_text(run_dir + "/model.bin"));
  EXPECT_EQ(read_text(ref + "/dataset.bin"), read_text(run_dir + "/dataset.bin"));
}

}  // namespace
