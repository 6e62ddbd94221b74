// Every bad scenario of the catalogue is refused by the core parser, without throwing, with a
// problem that names the field; and the good bases of the catalogue are accepted (so a refusal
// is about the edit, not the base).
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "catalogue.hpp"
#include "chainlab/files/scenario_json.hpp"

namespace chainlab::hardening {
namespace {

std::string report(const Parsed<Scenario>& parsed) {
    std::string text;
    for (const Problem& p : parsed.problems) text += toString(p) + "\n";
    return text;
}

TEST(ParserCatalogue, BasesAreValid) {
    for (const std::string* base : {&kUniform, &kDimensional}) {
        const Parsed<Scenario> parsed = scenarioFromText(*base, "base.json");
        EXPECT_TRUE(parsed.ok()) << report(parsed);
    }
}

class BadScenarioText : public ::testing::TestWithParam<BadScenario> {};

TEST_P(BadScenarioText, IsRefusedNamingTheField) {
    const BadScenario& bad = GetParam();
    ASSERT_EQ(bad.text.find("catalogue error"), std::string::npos) << bad.text;
    Parsed<Scenario> parsed;
    ASSERT_NO_THROW(parsed = scenarioFromText(bad.text, "case.json"));
    EXPECT_FALSE(parsed.value.has_value());
    ASSERT_FALSE(parsed.problems.empty());
    EXPECT_NE(report(parsed).find(bad.field), std::string::npos)
        << "expected a problem naming " << bad.field << ", got:\n"
        << report(parsed);
    for (const Problem& p : parsed.problems) {
        EXPECT_FALSE(p.field.empty());
        EXPECT_FALSE(p.message.empty());
    }
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadScenarioText, ::testing::ValuesIn(badScenarios()),
                         [](const ::testing::TestParamInfo<BadScenario>& info) {
                             return info.param.name;
                         });

// --set overrides that must be refused with the path they name, without throwing.
struct BadOverride {
    std::string name, assignment, field;
};
void PrintTo(const BadOverride& bad, std::ostream* os) {
    *os << bad.assignment;
}

class BadOverrideOfBasicScenario : public ::testing::TestWithParam<BadOverride> {};

TEST_P(BadOverrideOfBasicScenario, IsRefusedNamingThePath) {
    const BadOverride& bad = GetParam();
    nlohmann::json document = nlohmann::json::parse(kUniform);
    std::optional<Problem> problem;
    ASSERT_NO_THROW(problem = applyOverride(document, bad.assignment));
    std::string text = problem ? toString(*problem) : std::string();
    if (!problem) {
        Parsed<Scenario> parsed;
        ASSERT_NO_THROW(parsed = scenarioFromJson(document));
        EXPECT_FALSE(parsed.ok());
        text = report(parsed);
    }
    EXPECT_NE(text.find(bad.field), std::string::npos) << text;
}

INSTANTIATE_TEST_SUITE_P(
    Catalogue, BadOverrideOfBasicScenario,
    ::testing::Values(BadOverride{"no_equals", "chain.n", "chain.n"},
                      BadOverride{"empty_key", "=3", "=3"},
                      BadOverride{"empty_segment", "chain..n=3", "chain..n"},
                      BadOverride{"index_past_end", "view.oscillators.7=1", "view.oscillators.7"},
                      BadOverride{"index_beyond_size_t",
                                  "view.oscillators.99999999999999999999999=1",
                                  "view.oscillators.99999999999999999999999"},
                      BadOverride{"into_a_number", "chain.n.x=1", "chain.n.x"},
                      BadOverride{"omega_word", "excitation.Omega=fast", "excitation.Omega"},
                      BadOverride{"omega_overflow", "excitation.Omega=1e999", "excitation.Omega"},
                      BadOverride{"n_zero", "chain.n=0", "chain.n"},
                      BadOverride{"n_million", "chain.n=1000000", "chain.n"},
                      BadOverride{"chain_replaced_by_number", "chain=5", "chain"},
                      BadOverride{"unknown_key", "run.speed=3", "run.speed"},
                      BadOverride{"title_not_utf8", "title=caf\xc3\x28", "title"}),
    [](const ::testing::TestParamInfo<BadOverride>& info) { return info.param.name; });

}  // namespace
}  // namespace chainlab::hardening
