// The catalogue of bad scenarios, embedded in session files (.chainlab: {"schema": 1,
// "scenario": ...}) and opened with the GUI's loadSession, which is also what crash recovery
// runs on an autosave: refused with a problem naming the field, never a crash or a throw.
#include <gtest/gtest.h>

#include <QString>
#include <string>

#include <nlohmann/json.hpp>

#include "catalogue.hpp"
#include "files/SessionIO.hpp"
#include "process.hpp"

namespace chainlab::hardening {
namespace {

class BadSession : public ::testing::TestWithParam<BadScenario> {};

TEST_P(BadSession, IsRefusedNamingTheField) {
    const BadScenario& bad = GetParam();
    ScratchDir dir;
    const fs::path file = dir.path() / "case.chainlab";
    std::ofstream(file, std::ios::binary) << R"({"schema": 1, "scenario": )" << bad.text << "}";
    Parsed<ui::Session> parsed;
    ASSERT_NO_THROW(parsed = ui::loadSession(QString::fromStdString(file.string())));
    EXPECT_FALSE(parsed.value.has_value());
    ASSERT_FALSE(parsed.problems.empty());
    std::string report;
    for (const Problem& p : parsed.problems) report += toString(p) + "\n";
    // Inside valid JSON the field is known, below "scenario."; a syntax error names the file.
    if (nlohmann::json::accept(bad.text)) {
        EXPECT_NE(report.find("scenario." + bad.field), std::string::npos) << report;
    }
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadSession, ::testing::ValuesIn(badScenarios()),
                         [](const ::testing::TestParamInfo<BadScenario>& info) {
                             return info.param.name;
                         });

TEST(BadSession, BasesEmbeddedAreAccepted) {
    for (const std::string* base : {&kUniform, &kDimensional}) {
        ScratchDir dir;
        const fs::path file = dir.path() / "base.chainlab";
        std::ofstream(file, std::ios::binary) << R"({"schema": 1, "scenario": )" << *base << "}";
        const Parsed<ui::Session> parsed = ui::loadSession(QString::fromStdString(file.string()));
        EXPECT_TRUE(parsed.ok()) << (parsed.problems.empty() ? "" : toString(parsed.problems[0]));
    }
}

}  // namespace
}  // namespace chainlab::hardening
