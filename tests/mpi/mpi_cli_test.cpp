// chainlab-cli under mpirun: the cells of a map or sweep shared among 2 ranks give the files one
// process writes, byte for byte (the JSON's wall time and thread count aside); a lost rank and
// Ctrl+C end the job with the cells done written; shards merged equal the whole.
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli/cli_fixture.hpp"

namespace chainlab::clitest {
namespace {

using nlohmann::json;

// --allow-run-as-root: CI runs as root in a container, where Open MPI refuses to start without it.
const std::string kMpirun =
    std::string(CHAINLAB_MPIEXEC) + " --allow-run-as-root -np 2 --oversubscribe ";
// Cells that differ in cost (Ω from 0.3 to 2.5) and one failing column (α < 0).
const std::string kMap =
    " map --x alpha=-0.5,0.5,1,1.5 --y Omega:0.3:2.5:0.2 --oscillators 1,last"
    " --set run.tau_end=300 ";

json withoutRunFacts(const std::string& text) {
    json j = json::parse(text);
    j.erase("wall_seconds");
    j.erase("threads");
    j["provenance"].erase("command_line");  // names the run's own output files
    return j;
}

// The pid of the chainlab-cli process that mpirun started as `rank` with `marker` among its
// arguments (the test's own output file: other tests' MPI runs may run at the same time), or 0.
pid_t rankProcess(int rank, const std::string& marker) {
    const std::string wanted = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
    for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
        const std::string name = entry.path().filename();
        if (name.find_first_not_of("0123456789") != std::string::npos) continue;
        std::ifstream exe(entry.path() / "cmdline");
        const std::string command((std::istreambuf_iterator<char>(exe)),
                                  std::istreambuf_iterator<char>());
        if (command.find("chainlab-cli") == std::string::npos ||
            command.find(marker) == std::string::npos) {
            continue;
        }
        std::ifstream environ(entry.path() / "environ");
        std::string variable;
        while (std::getline(environ, variable, '\0')) {
            if (variable == wanted) return static_cast<pid_t>(std::stoi(name));
        }
    }
    return 0;
}

class MpiCli : public CliTest {
  protected:
    // A map of 368 long cells (tens of seconds on 2 cores), started in the background; `stop`
    // ends it once rank 0 reports its first finished cell. Few cells, so that rank 0 writes
    // its files well within the second mpirun grants between SIGTERM and SIGKILL.
    Result interruptedMap(const std::function<void()>& stop) const {
        const std::string command = kMpirun + CHAINLAB_CLI +
                                    " map --x alpha:0.5:2:0.1 --y Omega:0.3:2.5:0.1 --set"
                                    " run.tau_end=30000 --json " +
                                    path("cut.json") + " --csv " + path("cut.csv");
        Result r;
        std::thread runner([&] { r = runCommand(command); });
        // The progress line names the first finished cell ("map: 1/368 cells").
        for (int k = 0; k < 1200 && read("stderr.txt").find("/368 cells") == std::string::npos;
             ++k) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        stop();
        runner.join();
        return r;
    }

    void expectCellsDoneWritten() const {
        const json j = json::parse(read("cut.json"));
        std::size_t ok = 0, cancelled = 0, pending = 0;
        for (const json& cell : j["cells"]) {
            const std::string status = cell["status"];
            ok += status == "ok";
            cancelled += status == "cancelled";
            pending += status == "pending";
        }
        EXPECT_GT(ok, 0u);
        EXPECT_GT(cancelled, 0u);
        EXPECT_EQ(pending, 0u);
        EXPECT_EQ(ok + cancelled, j["cells"].size());
    }
};

TEST_F(MpiCli, AMapOverTwoRanksWritesWhatOneProcessWrites) {
    const Result one =
        run(kMap + "--threads 2 --csv " + path("one.csv") + " --json " + path("one.json"));
    ASSERT_EQ(one.code, 0) << one.err;
    const Result two = runCommand(kMpirun + CHAINLAB_CLI + kMap + "--csv " + path("two.csv") +
                                  " --json " + path("two.json"));
    ASSERT_EQ(two.code, 0) << two.err;
    EXPECT_NE(two.err.find("on each of 2 ranks"), std::string::npos) << two.err;
    const std::string csv = read("one.csv");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 4 * 12);
    EXPECT_NE(csv.find("failed: "), std::string::npos);  // the α < 0 cells fail alone
    EXPECT_EQ(read("two.csv"), csv);
    EXPECT_EQ(withoutRunFacts(read("two.json")), withoutRunFacts(read("one.json")));
}

TEST_F(MpiCli, ASweepWithChaosTestsOverTwoRanksEqualsOneProcess) {
    const std::string sweep =
        " sweep --param Omega --values 0.8,1.0,1.2,1.4,2.0 --set run.tau_end=200"
        " --lyapunov-periods 20 --json ";
    ASSERT_EQ(run(sweep + path("one.json") + " --csv " + path("one.csv")).code, 0);
    const Result two =
        runCommand(kMpirun + CHAINLAB_CLI + sweep + path("two.json") + " --csv " + path("two.csv"));
    ASSERT_EQ(two.code, 0) << two.err;
    EXPECT_EQ(read("two.csv"), read("one.csv"));
    EXPECT_EQ(withoutRunFacts(read("two.json")), withoutRunFacts(read("one.json")));
}

TEST_F(MpiCli, ABifurcationDiagramsDirectionsOnTwoRanksEqualOneProcess) {
    // The Duffing resonance of the basic set's first oscillator alone, up and down.
    const std::string diagram =
        " bifurcation --param Omega --from 1.8 --to 2.3 --step 0.05 --direction both"
        " --transient-periods 40 --periods 6 --oscillators 1,3 --json ";
    ASSERT_EQ(run(diagram + path("one.json") + " --csv " + path("one.csv")).code, 0);
    const Result two = runCommand(kMpirun + CHAINLAB_CLI + diagram + path("two.json") + " --csv " +
                                  path("two.csv"));
    ASSERT_EQ(two.code, 0) << two.err;
    const std::string csv = read("one.csv");
    EXPECT_NE(csv.find(",up,"), std::string::npos);
    EXPECT_NE(csv.find(",down,"), std::string::npos);
    EXPECT_EQ(read("two.csv"), csv);
    EXPECT_EQ(withoutRunFacts(read("two.json")), withoutRunFacts(read("one.json")));
}

TEST_F(MpiCli, ABasinMapOverTwoRanksEqualsOneProcess) {
    // The basic set's bistability at Ω = 2.074 (Fig. 6b) over X_10 and V_10.
    const std::string basins =
        " basins --x X0.1:-1:1:0.25 --y V0.1:-1:1:0.5 --periods 200 --quiet --json ";
    ASSERT_EQ(run(basins + path("one.json") + " --csv " + path("one.csv")).code, 0);
    const Result two = runCommand(kMpirun + CHAINLAB_CLI + basins + path("two.json") + " --csv " +
                                  path("two.csv"));
    ASSERT_EQ(two.code, 0) << two.err;
    EXPECT_EQ(read("two.csv"), read("one.csv"));
    json a = json::parse(read("one.json")), b = json::parse(read("two.json"));
    for (json* j : {&a, &b}) {
        j->erase("wall_time_s");
        j->erase("threads");
        (*j)["provenance"].erase("command_line");  // names the run's own output files
    }
    EXPECT_EQ(b, a);
    EXPECT_GE(a["attractors"].size(), 2u);
}

TEST_F(MpiCli, ReproduceSharesItsMapsCells) {
    const std::string fig = " reproduce fig13 --coarse --no-png --out ";
    std::filesystem::create_directories(path("one"));
    std::filesystem::create_directories(path("two"));
    ASSERT_EQ(run(fig + path("one")).code, 0);
    const Result two = runCommand(kMpirun + CHAINLAB_CLI + fig + path("two"));
    ASSERT_EQ(two.code, 0) << two.err;
    std::size_t compared = 0;
    for (const auto& entry : std::filesystem::directory_iterator(path("one"))) {
        if (entry.path().extension() != ".csv") continue;
        EXPECT_EQ(read("two/" + entry.path().filename().string()),
                  read("one/" + entry.path().filename().string()))
            << entry.path();
        ++compared;
    }
    EXPECT_GT(compared, 0u);
}

TEST_F(MpiCli, ShardsMergedAreTheWholeMap) {
    ASSERT_EQ(run(kMap + "--csv " + path("one.csv") + " --json " + path("one.json")).code, 0);
    for (int k = 1; k <= 3; ++k) {
        const std::string part = path("part" + std::to_string(k) + ".json");
        const Result r = run(kMap + "--shard " + std::to_string(k) + "/3 --json " + part);
        ASSERT_EQ(r.code, 0) << r.err;
        EXPECT_NE(r.err.find("map shard " + std::to_string(k) + "/3: 16/16 cells"),
                  std::string::npos)
            << r.err;
    }
    const Result merged =
        run("merge " + path("part1.json") + " " + path("part2.json") + " " + path("part3.json") +
            " --csv " + path("all.csv") + " --json " + path("all.json"));
    ASSERT_EQ(merged.code, 0) << merged.err;
    EXPECT_EQ(read("all.csv"), read("one.csv"));
    EXPECT_EQ(withoutRunFacts(read("all.json")), withoutRunFacts(read("one.json")));
}

TEST_F(MpiCli, BasinShardsMergedAreTheWholeBasinMap) {
    const std::string basins =
        " basins --x X0.1:-1:1:0.25 --y V0.1:-1:1:0.5 --periods 200 --quiet ";
    ASSERT_EQ(run(basins + "--csv " + path("one.csv") + " --json " + path("one.json")).code, 0);
    for (int k = 1; k <= 2; ++k) {
        const Result r = run(basins + "--shard " + std::to_string(k) + "/2 --json " +
                             path("part" + std::to_string(k) + ".json"));
        ASSERT_EQ(r.code, 0) << r.err;
    }
    const Result merged = run("merge " + path("part1.json") + " " + path("part2.json") + " --csv " +
                              path("all.csv") + " --json " + path("all.json"));
    ASSERT_EQ(merged.code, 0) << merged.err;
    EXPECT_EQ(read("all.csv"), read("one.csv"));
    json a = json::parse(read("one.json")), b = json::parse(read("all.json"));
    for (json* j : {&a, &b}) {
        j->erase("wall_time_s");
        j->erase("threads");
        (*j)["provenance"].erase("command_line");  // names the run's own output files
    }
    EXPECT_EQ(b, a);
    const Result missing = run("merge " + path("part2.json") + " --csv " + path("x.csv"));
    EXPECT_EQ(missing.code, 2);
    EXPECT_NE(missing.err.find("cells are in no part"), std::string::npos) << missing.err;
    const Result twice =
        run("merge " + path("part1.json") + " " + path("part1.json") + " --csv " + path("x.csv"));
    EXPECT_EQ(twice.code, 2);
    EXPECT_NE(twice.err.find(path("part1.json") + ": holds cell"), std::string::npos) << twice.err;
    const Result withCsv =
        run(basins + "--shard 1/2 --json " + path("p.json") + " --csv " + path("p.csv"));
    EXPECT_EQ(withCsv.code, 2);
    EXPECT_NE(withCsv.err.find("--shard: writes only --json"), std::string::npos) << withCsv.err;
}

TEST_F(MpiCli, MergeNamesTheMissingOrDoubledShard) {
    for (int k = 1; k <= 2; ++k) {
        ASSERT_EQ(run(kMap + "--shard " + std::to_string(k) + "/3 --json " +
                      path("part" + std::to_string(k) + ".json"))
                      .code,
                  0);
    }
    const Result missing =
        run("merge " + path("part1.json") + " " + path("part2.json") + " --csv " + path("all.csv"));
    EXPECT_EQ(missing.code, 2);
    EXPECT_NE(missing.err.find("16 of 48 cells are in no part"), std::string::npos) << missing.err;
    const Result twice = run("merge " + path("part1.json") + " " + path("part2.json") + " " +
                             path("part2.json") + " --csv " + path("all.csv"));
    EXPECT_EQ(twice.code, 2);
    EXPECT_NE(twice.err.find(path("part2.json") + ": computed cell"), std::string::npos)
        << twice.err;
    EXPECT_FALSE(std::filesystem::exists(path("all.csv")));
    const Result noJson = run(kMap + "--shard 1/3 --csv " + path("p.csv"));
    EXPECT_EQ(noJson.code, 2);
    EXPECT_NE(noJson.err.find("--json: a shard needs --json"), std::string::npos) << noJson.err;
    const Result badShard = run(kMap + "--shard 4/3 --json " + path("p.json"));
    EXPECT_EQ(badShard.code, 2);
    EXPECT_NE(badShard.err.find("--shard: must be K/N"), std::string::npos) << badShard.err;
}

TEST_F(MpiCli, ALostRankEndsTheJobWithTheCellsDoneWritten) {
    const Result r = interruptedMap([this] {
        const pid_t worker = rankProcess(1, path("cut.json"));
        ASSERT_NE(worker, 0);
        kill(worker, SIGKILL);
    });
    EXPECT_NE(r.code, 0);
    ASSERT_TRUE(std::filesystem::exists(path("cut.json"))) << r.err;
    expectCellsDoneWritten();
}

TEST_F(MpiCli, CtrlCEndsTheJobWithTheCellsDoneWritten) {
    const Result r = interruptedMap([this] {
        const pid_t root = rankProcess(0, path("cut.json"));
        ASSERT_NE(root, 0);
        // What a terminal's Ctrl+C does to the foreground job: every process gets SIGINT.
        kill(root, SIGINT);
        if (const pid_t worker = rankProcess(1, path("cut.json")); worker > 0) kill(worker, SIGINT);
    });
    EXPECT_EQ(r.code, 130) << r.err;
    ASSERT_TRUE(std::filesystem::exists(path("cut.json"))) << r.err;
    expectCellsDoneWritten();
}

}  // namespace
}  // namespace chainlab::clitest
