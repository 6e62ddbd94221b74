// Multistability maps (multistability.hpp): the single Duffing oscillator reaches two attractors
// inside its harmonic-balance bistable band and one outside; the starts are reproducible from
// the seed; the map does not depend on the thread count; an invalid cell fails alone.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "basins/duffing_harmonic_balance.hpp"
#include "chainlab/batch/multistability.hpp"

namespace chainlab {
namespace {

MultistabilityDefinition duffingOmegaMap() {
    MultistabilityDefinition d;
    d.base = testing::duffingOscillator(1.0);
    // Below, inside and above the band of folds 1.0823 / 1.1718.
    d.x = {"Omega", {0.9, 1.12, 1.3}};
    d.y = {"a0", {testing::kDuffingA0}};
    d.starts = 12;
    d.seed = 7;
    d.boxX = 1.0;
    d.boxV = 1.0;
    return d;
}

TEST(Multistability, TwoAttractorsInsideTheBistableBandOneOutside) {
    const MultistabilityMap map = runMultistability(duffingOmegaMap());
    ASSERT_EQ(map.cells.size(), 3u);
    const std::size_t expected[] = {1, 2, 1};
    for (std::size_t c = 0; c < 3; ++c) {
        EXPECT_EQ(map.cells[c].status, CellStatus::Ok);
        EXPECT_EQ(map.cells[c].attractors, expected[c]) << "Ω = " << map.cells[c].values[0];
        EXPECT_EQ(map.cells[c].notSettled + map.cells[c].diverged, 0u);
        EXPECT_EQ(map.cells[c].startIds.size(), 12u);
    }
    EXPECT_EQ(map.maxAttractors(), 2u);
}

TEST(Multistability, StartsComeFromTheSeedInTheBox) {
    MultistabilityDefinition d = duffingOmegaMap();
    const std::vector<double> a = multistabilityStarts(d), b = multistabilityStarts(d);
    EXPECT_EQ(a, b);
    ASSERT_EQ(a.size(), 24u);
    for (std::size_t s = 0; s < 12; ++s) {
        EXPECT_LE(std::fabs(a[2 * s]), 1.0);
        EXPECT_LE(std::fabs(a[2 * s + 1]), 1.0);
    }
    d.seed = 8;
    EXPECT_NE(multistabilityStarts(d), a);
}

TEST(Multistability, TheMapDoesNotDependOnTheThreadCount) {
    MultistabilityOptions one, two;
    one.threads = 1;
    two.threads = 2;
    const MultistabilityDefinition d = duffingOmegaMap();
    EXPECT_EQ(multistabilityToJson(runMultistability(d, one))["cells"],
              multistabilityToJson(runMultistability(d, two))["cells"]);
}

TEST(Multistability, AnInvalidCellFailsAloneAndBadDefinitionsAreNamed) {
    MultistabilityDefinition d = duffingOmegaMap();
    d.x.values = {-1.0, 1.3};  // Ω < 0 is invalid
    const MultistabilityMap map = runMultistability(d);
    EXPECT_EQ(map.cells[0].status, CellStatus::Failed);
    EXPECT_NE(map.cells[0].message.find("Omega"), std::string::npos) << map.cells[0].message;
    EXPECT_EQ(map.cells[1].status, CellStatus::Ok);
    EXPECT_EQ(map.cells[1].attractors, 1u);

    d = duffingOmegaMap();
    d.x.parameter = "X0.1";
    ASSERT_FALSE(validateMultistability(d).empty());
    EXPECT_EQ(validateMultistability(d)[0].field, "x");
    d = duffingOmegaMap();
    d.starts = 0;
    ASSERT_FALSE(validateMultistability(d).empty());
    EXPECT_EQ(validateMultistability(d)[0].field, "starts");
}

// The reader gives back what the writer wrote, key for key; a broken document is refused
// naming its key.
TEST(Multistability, TheJsonReadsBackExactly) {
    MultistabilityDefinition d = duffingOmegaMap();
    d.x.values = {0.9, 1.12};
    d.starts = 4;
    const MultistabilityMap map = runMultistability(d);
    const nlohmann::json j = multistabilityToJson(map);
    const Parsed<MultistabilityMap> back = multistabilityFromJson(nlohmann::json::parse(j.dump(1)));
    ASSERT_TRUE(back.ok()) << toString(back.problems.front());
    EXPECT_EQ(multistabilityToJson(*back.value), j);
    ASSERT_EQ(back.value->cells.size(), map.cells.size());
    for (std::size_t c = 0; c < map.cells.size(); ++c) {
        EXPECT_EQ(back.value->cells[c].attractors, map.cells[c].attractors);
        EXPECT_EQ(back.value->cells[c].startIds, map.cells[c].startIds);
        EXPECT_EQ(back.value->cells[c].values, map.cells[c].values);
    }
    EXPECT_EQ(back.value->maxAttractors(), map.maxAttractors());
    const auto problemOf = [&](const char* pointer, const nlohmann::json& value) {
        nlohmann::json bad = j;
        bad[nlohmann::json::json_pointer(pointer)] = value;
        const Parsed<MultistabilityMap> p = multistabilityFromJson(bad);
        return p.ok() ? std::string("(accepted)") : p.problems.front().field;
    };
    EXPECT_EQ(problemOf("/kind", "chainlab-basins"), "kind");
    EXPECT_EQ(problemOf("/definition/starts", "many"), "definition.starts");
    EXPECT_EQ(problemOf("/definition/x/parameter", "kappa"), "definition.x");
    EXPECT_EQ(problemOf("/cells/1/status", "done"), "cells[1].status");
    EXPECT_EQ(problemOf("/cells/0/attractors", 7), "cells[0].attractors");
    EXPECT_EQ(problemOf("/cells/1/x", 5.0), "cells[1].x");
}

}  // namespace
}  // namespace chainlab
