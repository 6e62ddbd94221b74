// Each command's options as its --help lists them, as its parser takes them and as the bash
// completion offers them. The three are made from one declaration; these tests check from the
// built program alone (its command table, help texts and script) that they agree.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace {

using Options = chainlab::clitest::CliTest;
using chainlab::clitest::Result;

// The commands of `chainlab-cli --help`: the rows "  NAME  summary" after "commands:".
std::vector<std::string> commandNames(const Result& help) {
    std::vector<std::string> names;
    std::istringstream lines(help.out.substr(help.out.find("commands:\n") + 10));
    for (std::string line; std::getline(lines, line) && !line.empty();) {
        const std::size_t end = line.find(' ', 2);
        if (line.rfind("  ", 0) == 0 && end != std::string::npos &&
            line.compare(end, 2, "  ") == 0) {
            names.push_back(line.substr(2, end - 2));
        }
    }
    return names;
}

// The option rows of a command's help: "  --name [METAVAR]  description" (and "  -h,--help").
// Value: whether the option takes a value (a metavar follows its name).
std::map<std::string, bool> helpOptions(const std::string& help) {
    std::map<std::string, bool> options;
    std::istringstream lines(help);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("  -", 0) != 0) continue;
        std::string name = line.substr(2, line.find(' ', 2) - 2);
        name = name.substr(name.rfind(',') == std::string::npos ? 0 : name.rfind(',') + 1);
        const std::size_t after = 2 + line.substr(2).find(name) + name.size();
        options[name] = after + 1 < line.size() && line[after] == ' ' && line[after + 1] != ' ';
    }
    return options;
}

// The positional arguments a command needs before its options, from its usage line.
std::vector<std::string> positionals(const std::string& help, const std::string& name) {
    const std::string lead = "usage: chainlab-cli " + name + " ";
    const std::size_t at = help.find(lead);
    if (at == std::string::npos) return {};
    const std::string next = help.substr(at + lead.size(), help.find(' ', at + lead.size()));
    if (next.rfind("FIG", 0) == 0) return {"fig6b"};
    if (next.rfind("PART", 0) == 0) return {"part.json"};
    if (next.rfind("SHELL", 0) == 0) return {"bash"};
    return {};
}

std::string joined(const std::vector<std::string>& words) {
    std::string text;
    for (const std::string& w : words) text += " " + w;
    return text;
}

TEST_F(Options, EveryCommandTakesExactlyTheOptionsItsHelpLists) {
    const std::vector<std::string> names = commandNames(run("--help"));
    ASSERT_GE(names.size(), 20u);
    std::map<std::string, std::map<std::string, bool>> listed;
    std::map<std::string, std::string> helps;
    std::set<std::string> everyOption;
    for (const std::string& name : names) {
        const Result help = run(name + " --help");
        ASSERT_EQ(help.code, 0) << name << ": " << help.err;
        EXPECT_EQ(run("help " + name).out, help.out) << name;
        helps[name] = help.out;
        listed[name] = helpOptions(help.out);
        EXPECT_EQ(listed[name].count("--help"), 1u) << name << "\n" << help.out;
        for (const auto& [option, valued] : listed[name]) everyOption.insert(option);
    }
    EXPECT_GE(everyOption.size(), 60u);
    for (const std::string& name : names) {
        SCOPED_TRACE(name);
        const std::string& help = helps[name];
        // Every listed option at once, then one that does not exist: the parser takes all the
        // listed ones (with a value where the help shows one) and refuses only the last.
        std::vector<std::string> args = positionals(help, name);
        for (const auto& [option, valued] : listed[name]) {
            if (option == "--help") continue;
            args.push_back(option);
            if (valued) args.push_back("1");
        }
        const Result all = run(name + joined(args) + " --zz-no-such-option");
        EXPECT_EQ(all.code, 2) << all.err;
        EXPECT_EQ(all.err, "chainlab-cli: unknown option --zz-no-such-option (see chainlab-cli " +
                               name + " --help)\n");
        // Every option of the other commands that this one does not list, at once, without
        // values: each is refused by name, on a line of its own. (One taken by the parser would
        // swallow the next as its value, and neither would be named.)
        std::vector<std::string> foreign;
        std::string expected;
        for (const std::string& option : everyOption) {
            if (listed[name].count(option) > 0) continue;
            foreign.push_back(option);
            expected += "chainlab-cli: unknown option " + option + " (see chainlab-cli " + name +
                        " --help)\n";
        }
        ASSERT_FALSE(foreign.empty());
        const Result refused = run(name + joined(positionals(help, name)) + joined(foreign));
        EXPECT_EQ(refused.code, 2);
        EXPECT_EQ(refused.err, expected);
    }
}

TEST_F(Options, UnknownRepeatedOrMalformedOptionsExitTwoNamingTheOption) {
    for (const std::string& name : commandNames(run("--help"))) {
        SCOPED_TRACE(name);
        const std::string help = run(name + " --help").out;
        const std::string lead = joined(positionals(help, name));
        const Result unknown = run(name + lead + " --frobnicate=3");
        EXPECT_EQ(unknown.code, 2);
        EXPECT_NE(unknown.err.find("unknown option --frobnicate "), std::string::npos)
            << unknown.err;
        EXPECT_TRUE(unknown.out.empty());
        // The first option (by name) that takes a value, given none and given twice (never the
        // repeatable --set: --preset comes first); the first flag, given a value.
        std::string valuedOption, flag;
        for (const auto& [option, valued] : helpOptions(help)) {
            if (valued && valuedOption.empty()) valuedOption = option;
            if (!valued && flag.empty() && option != "--help") flag = option;
        }
        ASSERT_FALSE(valuedOption.empty() && name != "presets" && name != "completion");
        if (!valuedOption.empty()) {
            const Result r = run(name + lead + " " + valuedOption);
            EXPECT_EQ(r.code, 2);
            EXPECT_EQ(r.err.rfind("chainlab-cli: " + valuedOption + " needs a value (", 0), 0u)
                << r.err;
            const Result twice =
                run(name + lead + " " + valuedOption + " 1 " + valuedOption + " 2");
            EXPECT_EQ(twice.code, 2);
            EXPECT_EQ(twice.err, "chainlab-cli: " + valuedOption + " is given more than once\n");
        }
        if (!flag.empty()) {
            const Result r = run(name + lead + " " + flag + "=yes");
            EXPECT_EQ(r.code, 2);
            EXPECT_EQ(r.err, "chainlab-cli: " + flag + " takes no value\n");
        }
    }
    EXPECT_EQ(files(), 0u);
}

TEST_F(Options, BashCompletionOffersExactlyTheOptionsOfTheHelp) {
    ASSERT_EQ(run("completion bash > " + path("completion.bash")).code, 0);
    for (const std::string& name : commandNames(run("--help"))) {
        SCOPED_TRACE(name);
        const std::string call = "source " + path("completion.bash") +
                                 "; COMP_WORDS=(chainlab-cli " + name +
                                 " --); COMP_CWORD=2; _chainlab_cli; echo \"${COMPREPLY[*]}\"";
        std::set<std::string> offered;
        std::istringstream words(runCommand("bash -c '" + call + "'").out);
        for (std::string w; words >> w;) offered.insert(w);
        std::set<std::string> listed;
        for (const auto& [option, valued] : helpOptions(run(name + " --help").out)) {
            listed.insert(option);
        }
        EXPECT_EQ(offered, listed);
    }
}

}  // namespace
