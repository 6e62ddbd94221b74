// chainlab-cli against the catalogue of bad inputs: every bad scenario file, option,
// override, preset or output path ends with exit code 2, one stderr line per problem naming the
// field, nothing on stdout, no output file and no temporary file left. Solver failures end with
// exit code 3 and the data computed so far; Ctrl+C at any moment leaves a consistent trace.
// The command-line conventions (--help, --version, per-command help) are checked too.
#include <gtest/gtest.h>

#include <fstream>
#include <optional>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "catalogue.hpp"
#include "process.hpp"

namespace chainlab::hardening {
namespace {

// Plain string scans instead of <regex>: std::regex costs this file 40 s of compile time under
// ASan, for three patterns.
std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos;
         at = text.find(from, at + to.size())) {
        text.replace(at, from.size(), to);
    }
    return text;
}
bool isNameChar(char ch, bool first) {
    return (ch >= 'a' && ch <= 'z') || (!first && ((ch >= '0' && ch <= '9') || ch == '-'));
}
// The length of the name [a-z][a-z0-9-]* at text[at], 0 if none.
std::size_t nameLength(const std::string& text, std::size_t at) {
    std::size_t end = at;
    while (end < text.size() && isNameChar(text[end], end == at)) ++end;
    return end - at;
}

// One scratch tree per case: cwd/ (the process's directory, holding case.json), out/ (where it
// is told to write), and the captured stdout/stderr beside them.
class CliCase {
  public:
    CliCase() {
        fs::create_directories(cwd());
        fs::create_directories(out());
    }
    fs::path cwd() const { return scratch_.path() / "cwd"; }
    fs::path out() const { return scratch_.path() / "out"; }
    fs::path root() const { return scratch_.path(); }
    fs::path write(const std::string& name, const std::string& text) const {
        const fs::path path = cwd() / name;
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }
    Outcome cli(std::vector<std::string> args,
                const std::function<void(pid_t, std::chrono::milliseconds)>& whileRunning = {}) {
        args.insert(args.begin(), cliPath());
        return run(args, cwd(), root(), whileRunning);
    }
    std::vector<std::string> outputs() const {
        std::vector<std::string> files;
        for (const auto& entry : fs::directory_iterator(out())) files.push_back(entry.path());
        return files;
    }

  private:
    ScratchDir scratch_;
};

std::string describe(const Outcome& o) {
    return "exit " + std::to_string(o.exitCode) +
           (o.signal ? " signal " + std::to_string(o.signal) : "") +
           (o.timedOut ? " (timed out)" : "") + "\nstdout: " + o.out.substr(0, 400) +
           "\nstderr: " + o.err.substr(0, 2000);
}

// The contract for refused input.
void expectRefused(const CliCase& c, const Outcome& o, const std::string& field) {
    EXPECT_EQ(o.exitCode, 2) << describe(o);
    EXPECT_EQ(o.signal, 0) << describe(o);
    EXPECT_NE(o.err.find(field), std::string::npos) << "stderr does not name " << field << "\n"
                                                    << describe(o);
    std::istringstream lines(o.err);
    for (std::string line; std::getline(lines, line);) {
        EXPECT_EQ(line.rfind("chainlab-cli: ", 0), 0u) << "unprefixed stderr line: " << line;
    }
    EXPECT_TRUE(o.out.empty()) << describe(o);
    EXPECT_TRUE(c.outputs().empty()) << "output left: " << c.outputs().front();
    EXPECT_TRUE(leftoverTemporaries(c.root()).empty())
        << "temporary left: " << leftoverTemporaries(c.root()).front();
}

TEST(CliCatalogue, CliIsThere) {
    ASSERT_TRUE(fs::exists(cliPath())) << "set CHAINLAB_CLI";
}

class BadScenarioFile : public ::testing::TestWithParam<BadScenario> {};

TEST_P(BadScenarioFile, SimulateExitsTwoNamingTheField) {
    CliCase c;
    const fs::path file = c.write("case.json", GetParam().text);
    const Outcome o =
        c.cli({"simulate", "--scenario", file.string(), "--csv", (c.out() / "trace.csv").string(),
               "--json", (c.out() / "summary.json").string()});
    expectRefused(c, o, GetParam().field);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadScenarioFile, ::testing::ValuesIn(badScenarios()),
                         [](const ::testing::TestParamInfo<BadScenario>& info) {
                             return info.param.name;
                         });

// Bad options, overrides, presets and output paths. "{out}", "{cwd}" are replaced by the
// case's directories; a file named "a-file" exists in cwd.
struct BadCommandLine {
    std::string name;
    std::vector<std::string> args;
    std::string field;
};
void PrintTo(const BadCommandLine& bad, std::ostream* os) {
    for (const std::string& a : bad.args) *os << a << " ";
}

class BadCommand : public ::testing::TestWithParam<BadCommandLine> {};

TEST_P(BadCommand, ExitsTwoNamingTheCulprit) {
    CliCase c;
    c.write("a-file", "not a directory\n");
    std::vector<std::string> args;
    for (std::string a : GetParam().args) {
        args.push_back(
            replaceAll(replaceAll(a, "{out}", c.out().string()), "{cwd}", c.cwd().string()));
    }
    const Outcome o = c.cli(args);
    expectRefused(c, o, GetParam().field);
}

const std::vector<std::string> kShort = {"--set", "run.tau_end=30"};

std::vector<std::string> simulate(std::vector<std::string> more) {
    std::vector<std::string> args{"simulate", "--preset", "fig6b"};
    args.insert(args.end(), kShort.begin(), kShort.end());
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

INSTANTIATE_TEST_SUITE_P(
    Catalogue, BadCommand,
    ::testing::ValuesIn(std::vector<BadCommandLine>{
        BadCommandLine{"unknown_command", {"simulat"}, "\"simulat\""},
        BadCommandLine{"unknown_option", simulate({"--frobnicate"}), "--frobnicate"},
        BadCommandLine{"option_without_value", {"simulate", "--csv"}, "--csv"},
        BadCommandLine{"flag_with_value", {"simulate", "--quiet=yes"}, "--quiet"},
        BadCommandLine{"stray_argument", {"simulate", "fig6b"}, "\"fig6b\""},
        BadCommandLine{"preset_does_not_exist",
                       {"simulate", "--preset", "fig99", "--csv", "{out}/t.csv"},
                       "preset"},
        BadCommandLine{"preset_with_path", {"simulate", "--preset", "../presets/fig6b"}, "preset"},
        BadCommandLine{"preset_and_scenario",
                       {"simulate", "--preset", "fig6b", "--scenario", "x.json"},
                       "--preset"},
        BadCommandLine{"scenario_file_missing",
                       {"simulate", "--scenario", "{cwd}/missing.json", "--csv", "{out}/t.csv"},
                       "missing.json"},
        BadCommandLine{
            "scenario_is_directory", {"simulate", "--scenario", "{cwd}"}, "is a directory"},
        BadCommandLine{"set_without_equals", simulate({"--set", "chain.n"}), "chain.n"},
        BadCommandLine{"set_index_beyond_size_t",
                       simulate({"--set", "view.oscillators.99999999999999999999999=1"}),
                       "view.oscillators.99999999999999999999999"},
        BadCommandLine{"set_into_number", simulate({"--set", "chain.n.x=1"}), "chain.n.x"},
        BadCommandLine{"set_n_zero", simulate({"--set", "chain.n=0"}), "chain.n"},
        BadCommandLine{"set_n_million", simulate({"--set", "chain.n=1000000"}), "chain.n"},
        BadCommandLine{"set_omega_nan", simulate({"--set", "excitation.Omega=NaN"}),
                       "excitation.Omega"},
        BadCommandLine{"set_omega_zero", simulate({"--set", "excitation.Omega=0"}),
                       "excitation.Omega"},
        BadCommandLine{"set_tau_end_zero", simulate({"--set", "run.tau_end=0"}), "run.tau_end"},
        BadCommandLine{"set_negative_mass",
                       {"simulate", "--preset", "fig2", "--set", "chain.dimensional.m.1=-4"},
                       "chain.dimensional.m[1]"},
        BadCommandLine{"set_unknown_key", simulate({"--set", "run.speed=2"}), "run.speed"},
        BadCommandLine{"set_title_not_utf8",
                       {"sweep", "--preset", "fig6b", "--set", "title=\xff", "--param", "a0",
                        "--values", "0.5", "--json", "{out}/s.json"},
                       "title"},
        BadCommandLine{"csv_directory_missing", simulate({"--csv", "{out}/no/such/t.csv"}),
                       "--csv"},
        BadCommandLine{"csv_parent_is_a_file", simulate({"--csv", "{cwd}/a-file/t.csv"}), "--csv"},
        BadCommandLine{"json_in_proc", simulate({"--json", "/proc/chainlab-summary.json"}),
                       "--json"},
        // Only found when the finished file is renamed onto a directory: after the run.
        BadCommandLine{"csv_is_a_directory", simulate({"--csv", "{out}"}), "--csv"},
        BadCommandLine{"json_is_a_directory", simulate({"--json", "{out}"}), "--json"},
        BadCommandLine{"second_output_unwritable",
                       simulate({"--csv", "{out}/t.csv", "--json", "{out}/no/such/s.json"}),
                       "--json"},
        BadCommandLine{"slowflow_unwritable",
                       {"slowflow", "--preset", "fig6b", "--error-csv", "{out}/no/e.csv"},
                       "--error-csv"},
        BadCommandLine{"modes_unwritable", {"modes", "--json", "{out}/no/m.json"}, "--json"},
        BadCommandLine{"response_points_one", {"response", "--points", "1"}, "--points"},
        BadCommandLine{"response_from_word", {"response", "--from", "low"}, "--from"},
        BadCommandLine{"response_to_below_from", {"response", "--from", "2", "--to", "1"}, "--to"},
        BadCommandLine{"sweep_unknown_parameter",
                       {"sweep", "--preset", "fig6b", "--param", "nope", "--from", "0", "--to", "1",
                        "--step", "0.5", "--csv", "{out}/s.csv"},
                       "--param"},
        BadCommandLine{"map_axis_without_step",
                       {"map", "--preset", "fig6b", "--x", "Omega:1:2", "--y",
                        "excitation.a0:0.1:0.2:0.1", "--csv", "{out}/m.csv"},
                       "--x"},
        BadCommandLine{
            "reproduce_unknown_figure", {"reproduce", "fig99", "--out", "{out}/r"}, "fig99"}}),
    [](const ::testing::TestParamInfo<BadCommandLine>& info) { return info.param.name; });

// A CSV trace is consistent when it has the header and only complete rows of finite numbers
// with τ increasing, and ends with a newline.
void expectConsistentTrace(const fs::path& csv, std::size_t n, std::size_t minimumRows) {
    const std::string text = slurp(csv);
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n');
    std::istringstream lines(text);
    std::string header;
    std::getline(lines, header);
    std::string expected = "tau,X0";
    for (std::size_t i = 1; i <= n; ++i) expected += ",X" + std::to_string(i);
    for (std::size_t i = 1; i <= n; ++i) expected += ",V" + std::to_string(i);
    EXPECT_EQ(header, expected);
    std::size_t rows = 0;
    double lastTau = -1.0;
    for (std::string line; std::getline(lines, line); ++rows) {
        std::istringstream fields(line);
        std::size_t count = 0;
        for (std::string f; std::getline(fields, f, ','); ++count) {
            const double v = std::strtod(f.c_str(), nullptr);
            if (count == 0) {
                ASSERT_GT(v, lastTau) << "row " << rows;
                lastTau = v;
            }
        }
        ASSERT_EQ(count, 2 * n + 2) << "incomplete row " << rows << ": " << line;
    }
    EXPECT_GE(rows, minimumRows);
}

struct SolverFault {
    std::string name;
    std::vector<std::string> sets;
    std::string message;
};
void PrintTo(const SolverFault& fault, std::ostream* os) {
    *os << fault.name;
}

class SolverFailure : public ::testing::TestWithParam<SolverFault> {};

TEST_P(SolverFailure, ExitsThreeKeepingTheDataSoFar) {
    CliCase c;
    std::vector<std::string> args{"simulate", "--preset",
                                  "fig6b",    "--quiet",
                                  "--csv",    (c.out() / "t.csv").string(),
                                  "--json",   (c.out() / "s.json").string()};
    for (const std::string& s : GetParam().sets) {
        args.push_back("--set");
        args.push_back(s);
    }
    const Outcome o = c.cli(args);
    EXPECT_EQ(o.exitCode, 3) << describe(o);
    EXPECT_NE(o.err.find("solver failed: "), std::string::npos) << describe(o);
    EXPECT_NE(o.err.find(GetParam().message), std::string::npos) << describe(o);
    expectConsistentTrace(c.out() / "t.csv", 3, 1);
    const nlohmann::json summary = nlohmann::json::parse(slurp(c.out() / "s.json"));
    EXPECT_EQ(summary.at("status"), "failed");
    EXPECT_NE(summary.at("message").get<std::string>().find(GetParam().message), std::string::npos);
    EXPECT_TRUE(leftoverTemporaries(c.root()).empty());
}

INSTANTIATE_TEST_SUITE_P(
    Catalogue, SolverFailure,
    ::testing::Values(SolverFault{"blow_up_to_infinity", {"initial.X0=1e120"}, "non-finite"},
                      SolverFault{"step_size_underflow",
                                  {"run.rtol=1e-300", "run.atol=1e-300"},
                                  "step size underflow"}),
    [](const ::testing::TestParamInfo<SolverFault>& info) { return info.param.name; });

TEST(SolverFailure, SlowFlowBlowUpExitsThree) {
    CliCase c;
    const Outcome o = c.cli({"slowflow", "--preset", "fig6b", "--quiet", "--set",
                             "initial.X0=1e120", "--csv", (c.out() / "a.csv").string()});
    EXPECT_EQ(o.exitCode, 3) << describe(o);
    EXPECT_TRUE(fs::exists(c.out() / "a.csv"));
    EXPECT_TRUE(leftoverTemporaries(c.root()).empty());
}

// Ctrl+C at different moments of a long run. A parameter p >= 0 sends it p ms after the start
// (maybe before chainlab-cli has installed its handler, during exec or dynamic loading); p < 0
// sends it (-p - 1) ms after the trace file first has data in it.
class Interrupt : public ::testing::TestWithParam<int> {};

TEST_P(Interrupt, LeavesAConsistentTrace) {
    const int p = GetParam();
    CliCase c;
    const fs::path csv = c.out() / "t.csv";
    bool sent = false;
    std::optional<std::chrono::milliseconds> dataSeen;
    const Outcome o = c.cli({"simulate", "--preset", "fig6b", "--quiet", "--set", "run.tau_end=1e7",
                             "--csv", csv.string(), "--json", (c.out() / "s.json").string()},
                            [&](pid_t pid, std::chrono::milliseconds elapsed) {
                                if (sent) return;
                                if (p < 0 && !dataSeen) {
                                    for (const auto& f : fs::directory_iterator(c.out())) {
                                        std::error_code ec;
                                        if (fs::file_size(f.path(), ec) > 0 && !ec)
                                            dataSeen = elapsed;
                                    }
                                }
                                const bool due =
                                    p >= 0 ? elapsed.count() >= p
                                           : dataSeen && (elapsed - *dataSeen).count() >= -p - 1;
                                if (due) {
                                    ::kill(pid, SIGINT);
                                    sent = true;
                                }
                            });
    ASSERT_TRUE(sent);
    EXPECT_TRUE(leftoverTemporaries(c.root()).empty());
    if (o.signal == SIGINT) {
        // Killed before the handler was in place: then nothing may have been written yet.
        EXPECT_GE(p, 0) << "the handler must be in place once data is written";
        EXPECT_TRUE(c.outputs().empty());
        return;
    }
    EXPECT_EQ(o.exitCode, 130) << describe(o);
    EXPECT_NE(o.err.find("interrupted"), std::string::npos) << describe(o);
    if (fs::exists(csv) && fs::file_size(csv) > 0) expectConsistentTrace(csv, 3, 0);
    const nlohmann::json summary = nlohmann::json::parse(slurp(c.out() / "s.json"));
    EXPECT_EQ(summary.at("status"), "cancelled");
}

INSTANTIATE_TEST_SUITE_P(Catalogue, Interrupt, ::testing::Values(0, 5, 20, 60, -1, -101),
                         [](const ::testing::TestParamInfo<int>& info) {
                             const int p = info.param;
                             return p < 0 ? "after_data_plus_" + std::to_string(-p - 1) + "ms"
                                          : "after_start_plus_" + std::to_string(p) + "ms";
                         });

// Ctrl+C in floquet, in each of its two long phases: the run to tau_end that gives the guess
// (a run of minutes) and the shooting itself (a chain of 300: every period map integrates 600
// tangent columns). It ends with exit 130 soon after the signal and writes nothing.
struct FloquetPhase {
    std::string name;
    std::vector<std::string> args;
    std::string said;
};
void PrintTo(const FloquetPhase& phase, std::ostream* os) {
    *os << phase.name;
}
class FloquetInterrupt : public ::testing::TestWithParam<FloquetPhase> {};

TEST_P(FloquetInterrupt, ExitsWith130AndWritesNothing) {
    CliCase c;
    std::vector<std::string> args{"floquet", "--json", (c.out() / "f.json").string()};
    args.insert(args.end(), GetParam().args.begin(), GetParam().args.end());
    std::optional<std::chrono::milliseconds> sentAt;
    const auto start = std::chrono::steady_clock::now();
    const Outcome o = c.cli(args, [&](pid_t pid, std::chrono::milliseconds elapsed) {
        if (!sentAt && elapsed.count() >= 400) {  // long after the handler is in place
            ::kill(pid, SIGINT);
            sentAt = elapsed;
        }
    });
    ASSERT_TRUE(sentAt);
    const auto took = std::chrono::duration_cast<std::chrono::milliseconds>(
        std::chrono::steady_clock::now() - start);
    EXPECT_EQ(o.exitCode, 130) << describe(o);
    EXPECT_NE(o.err.find("interrupted " + GetParam().said), std::string::npos) << describe(o);
    EXPECT_LT((took - *sentAt).count(), 3000) << "the cancel flag is not polled";
    EXPECT_TRUE(c.outputs().empty()) << c.outputs().front();
    EXPECT_TRUE(leftoverTemporaries(c.root()).empty());
    EXPECT_TRUE(o.out.empty()) << describe(o);  // --json: the table is on stdout otherwise
}

std::vector<std::string> shootingFromRest(int n) {
    std::string zeros = "0";
    for (int k = 1; k < 2 * n; ++k) zeros += ",0";
    return {"--quiet", "--set",       "chain.n=" + std::to_string(n),
            "--state", zeros,         "--max-iterations",
            "10000",   "--tolerance", "1e-15"};
}

INSTANTIATE_TEST_SUITE_P(
    Catalogue, FloquetInterrupt,
    ::testing::Values(FloquetPhase{"guess_run",
                                   {"--quiet", "--preset", "fig6b", "--set", "run.tau_end=1e7"},
                                   "during the run giving the guess"},
                      FloquetPhase{"shooting", shootingFromRest(300), "after"}),
    [](const ::testing::TestParamInfo<FloquetPhase>& info) { return info.param.name; });

// Command-line conventions: help on stdout with exit 0, the version, per-command help.
std::vector<std::string> commandNames() {
    CliCase c;
    const Outcome o = c.cli({"--help"});
    std::vector<std::string> names;
    const std::string table = o.out.substr(o.out.find("commands:\n") + 10);
    std::istringstream lines(table);
    // Rows "  NAME  description": two spaces, a name, at least two spaces.
    for (std::string line; std::getline(lines, line) && !line.empty();) {
        const std::size_t length = line.rfind("  ", 0) == 0 ? nameLength(line, 2) : 0;
        if (length > 0 && line.compare(2 + length, 2, "  ") == 0) {
            names.push_back(line.substr(2, length));
        }
    }
    return names;
}

TEST(CliConventions, HelpAndVersion) {
    CliCase c;
    for (const char* flag : {"--help", "-h", "help"}) {
        const Outcome o = c.cli({flag});
        EXPECT_EQ(o.exitCode, 0) << flag;
        EXPECT_NE(o.out.find("usage: chainlab-cli COMMAND"), std::string::npos) << flag;
        EXPECT_TRUE(o.err.empty()) << flag;
    }
    for (const char* flag : {"--version", "-V"}) {
        const Outcome o = c.cli({flag});
        EXPECT_EQ(o.exitCode, 0);
        EXPECT_EQ(o.out, "chainlab-cli " CHAINLAB_EXPECTED_VERSION "\n");
        EXPECT_TRUE(o.err.empty());
    }
    EXPECT_GE(commandNames().size(), 5u);
}

TEST(CliConventions, NoArgumentsIsAUsageErrorWithHelpOnStderr) {
    CliCase c;
    const Outcome o = c.cli({});
    EXPECT_EQ(o.exitCode, 2);
    EXPECT_TRUE(o.out.empty());
    EXPECT_NE(o.err.find("usage: chainlab-cli COMMAND"), std::string::npos) << o.err;
}

TEST(CliConventions, EveryCommandHasHelpListingOnlyOptionsItTakes) {
    for (const std::string& name : commandNames()) {
        CliCase c;
        for (const std::vector<std::string>& ask :
             {std::vector<std::string>{name, "--help"}, {name, "-h"}, {"help", name}}) {
            const Outcome o = c.cli(ask);
            EXPECT_EQ(o.exitCode, 0) << name;
            EXPECT_NE(o.out.find("usage: chainlab-cli " + name), std::string::npos) << o.out;
            EXPECT_TRUE(o.err.empty()) << name << ": " << o.err;
        }
        // Each option the help lists is known to the parser: followed by a value and an
        // option that does not exist, the complaint is about the latter (or the stray value).
        const std::string usage = c.cli({name, "--help"}).out;
        std::set<std::string> options;
        // Every "--name" at the start or after one of " [(|".
        for (std::size_t at = usage.find("--"); at != std::string::npos;
             at = usage.find("--", at + 2)) {
            const std::size_t length = nameLength(usage, at + 2);
            if (length > 0 &&
                (at == 0 || std::string(" [(|").find(usage[at - 1]) != std::string::npos)) {
                options.insert(usage.substr(at, 2 + length));
            }
        }
        options.erase("--help");
        for (const std::string& opt : options) {
            std::vector<std::string> args{name};
            if (usage.find(name + " FIG") != std::string::npos) args.push_back("fig6b");
            args.insert(args.end(), {opt, "1", "--zz-no-such-option"});
            const Outcome o = c.cli(args);
            EXPECT_EQ(o.exitCode, 2) << name << " " << opt << "\n" << describe(o);
            EXPECT_EQ(o.err.find("unknown option " + opt + " "), std::string::npos)
                << name << " --help lists " << opt << " but does not take it";
        }
    }
}

}  // namespace
}  // namespace chainlab::hardening
