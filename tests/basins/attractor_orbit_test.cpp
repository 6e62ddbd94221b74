// The periodic orbits through a basin map's attractors (attractor_orbits.hpp): inside the single
// Duffing oscillator's bistable band each attractor is a stable orbit found by shooting from its
// section point, on the harmonic-balance branch; the JSON carries it.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include <nlohmann/json.hpp>

#include "basins/duffing_harmonic_balance.hpp"
#include "chainlab/batch/basins.hpp"
#include "chainlab/integrate/flow_map.hpp"
#include "chainlab/nonlinear/periodic_orbit.hpp"

namespace chainlab {
namespace {

using testing::duffingOscillator;
using testing::harmonicBalanceAmplitudes;
using testing::kDuffingA0;

TEST(AttractorOrbits, DuffingAttractorsAreTheStableShotOrbitsOnTheHarmonicBalanceBranches) {
    const double Omega = 1.12;
    BasinMapDefinition d;
    d.base = duffingOscillator(Omega);
    d.x = {"X0.1", rangeValues(-1.0, 1.0, 0.25)};
    d.y = {"V0.1", rangeValues(-1.0, 1.0, 0.25)};
    const BasinMap map = runBasinMap(d);
    const std::vector<double> hb = harmonicBalanceAmplitudes(Omega);
    ASSERT_EQ(hb.size(), 3u);
    const nlohmann::json j = basinMapToJson(map);
    std::vector<double> amplitudes;
    for (std::size_t k = 0; k < map.attractors.size(); ++k) {
        const Attractor& a = map.attractors[k];
        if (a.kind != AttractorKind::Periodic) {
            EXPECT_TRUE(j["attractors"][k]["orbit"].is_null()) << a.label;
            continue;
        }
        const AttractorOrbit& o = a.orbit;
        ASSERT_TRUE(o.converged) << a.label << ": " << o.message;
        // The run's point is within its settle or extrapolation accuracy of the exact orbit.
        EXPECT_TRUE(o.matched) << a.label;
        EXPECT_LE(o.distance, 2e-3) << a.label;
        EXPECT_TRUE(o.stable) << a.label;
        ASSERT_EQ(o.multipliers.size(), 2u);
        for (const auto& mu : o.multipliers) EXPECT_LT(std::abs(mu), 1.0) << a.label;
        // Liouville: μ1 μ2 = exp(−γT) for the single oscillator.
        const double T = 2.0 * M_PI / Omega;
        EXPECT_NEAR(std::abs(o.multipliers[0] * o.multipliers[1]),
                    std::exp(-testing::kDuffingGamma * T), 1e-8);
        // An independent period of the flow returns to the orbit's state.
        const FlowMap once =
            flowMap(ChainDynamics(d.base.buildChain(), d.base.excitation, d.base.friction), o.state,
                    0.0, T, false, FlowSettings{});
        ASSERT_TRUE(once.ok);
        for (std::size_t i = 0; i < 2; ++i) EXPECT_NEAR(once.state[i], o.state[i], 1e-8);
        // Its amplitude (u = X_1 − X_0 at τ = kT, X_0 = a0 there) on a stable branch.
        amplitudes.push_back(std::hypot(o.state[0] - kDuffingA0, o.state[1] / Omega));
        const nlohmann::json& orbit = j["attractors"][k]["orbit"];
        EXPECT_EQ(orbit["stable"], true);
        EXPECT_EQ(orbit["matched"], true);
        EXPECT_EQ(orbit["moduli"].size(), 2u);
        EXPECT_DOUBLE_EQ(orbit["state"]["X"][0].get<double>(), o.state[0]);
    }
    ASSERT_EQ(amplitudes.size(), 2u);
    std::sort(amplitudes.begin(), amplitudes.end());
    EXPECT_NEAR(amplitudes[0], hb[0], 0.005 * hb[0]);
    EXPECT_NEAR(amplitudes[1], hb[2], 0.02 * hb[2]);
}

TEST(AttractorOrbits, NotShotWhenSwitchedOff) {
    BasinMapDefinition d;
    d.base = duffingOscillator(1.3);
    d.x = {"X0.1", {0.0}};
    d.y = {"V0.1", {0.0}};
    d.settings.shootOrbits = false;
    const BasinMap map = runBasinMap(d);
    ASSERT_EQ(map.cells[0], 0);
    EXPECT_FALSE(map.attractors[0].orbit.converged);
    EXPECT_TRUE(basinMapToJson(map)["attractors"][0]["orbit"].is_null());
}

}  // namespace
}  // namespace chainlab
