// The "Dry friction" toggle: at the core, switching friction on in a running simulation leaves
// the trajectory untouched before the switch and changes it after; in the widget, toggling
// emits frictionChanged with enabled = true (and setFriction, the panel's echo, emits nothing).
// The views draw through the windowless host CHAINLAB_GL_HOST names (ctest runs each).
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QSignalSpy>
#include <QTest>
#include <algorithm>
#include <cmath>

#include "ChainView.hpp"
#include "GoldenStates.hpp"
#include "chainlab/integrate/simulate.hpp"

using namespace chainlab;
using namespace chainlab::ui;

namespace {

struct Recorded {
    std::vector<double> tau, X;
};

ChunkSink recorder(Recorded& r) {
    return [&r](TraceChunkPtr chunk) {
        r.tau.insert(r.tau.end(), chunk->tau.begin(), chunk->tau.end());
        r.X.insert(r.X.end(), chunk->X.begin(), chunk->X.end());
    };
}

}  // namespace

TEST(DryFrictionToggle, FrictionSwitchedOnLiveChangesTheTrajectoryOnlyAfterTheSwitch) {
    Scenario scenario = basicScenario(3);
    scenario.friction.enabled = false;
    scenario.friction.mu = 0.05;
    scenario.friction.eta = 1e5;
    Simulator plain(scenario), switched(scenario);
    Recorded a, b;
    const double tauSwitch = 30.0, tauEnd = 45.0;
    ASSERT_EQ(plain.advanceTo(tauSwitch, recorder(a)).status, RunStatus::Finished);
    ASSERT_EQ(switched.advanceTo(tauSwitch, recorder(b)).status, RunStatus::Finished);
    ASSERT_EQ(a.X, b.X);  // identical before the toggle
    const std::size_t before = a.X.size();

    Friction on = scenario.friction;
    on.enabled = true;
    switched.setFriction(on);
    EXPECT_TRUE(switched.friction().enabled);
    ASSERT_EQ(plain.advanceTo(tauEnd, recorder(a)).status, RunStatus::Finished);
    ASSERT_EQ(switched.advanceTo(tauEnd, recorder(b)).status, RunStatus::Finished);
    ASSERT_EQ(a.X.size(), b.X.size());
    double largest = 0.0;
    for (std::size_t k = before; k < a.X.size(); ++k)
        largest = std::max(largest, std::abs(a.X[k] - b.X[k]));
    // μ = 0.05 against amplitudes of ~0.3: the friction force changes X visibly within 15 τ.
    EXPECT_GT(largest, 1e-2);
}

TEST(DryFrictionToggle, ToggleOnTheViewEmitsFrictionChangedWithEnabled) {
    ChainView view;
    Friction f;
    f.enabled = false;
    f.mu = 0.03;
    f.eta = 2e4;
    QSignalSpy spy(&view, &ChainView::frictionChanged);
    view.setFriction(f);  // the panel's echo: no signal back
    EXPECT_EQ(spy.count(), 0);
    auto* toggle = view.findChild<QCheckBox*>(QStringLiteral("frictionToggle"));
    ASSERT_NE(toggle, nullptr);
    EXPECT_FALSE(toggle->isChecked());
    EXPECT_EQ(toggle->text(), QStringLiteral("Dry friction"));

    toggle->click();
    ASSERT_EQ(spy.count(), 1);
    const auto emitted = spy.takeFirst().at(0).value<Friction>();
    EXPECT_TRUE(emitted.enabled);
    EXPECT_DOUBLE_EQ(emitted.mu, 0.03);
    EXPECT_DOUBLE_EQ(emitted.eta, 2e4);
    EXPECT_TRUE(view.friction().enabled);

    toggle->click();
    ASSERT_EQ(spy.count(), 1);
    EXPECT_FALSE(spy.takeFirst().at(0).value<Friction>().enabled);
}

TEST(DryFrictionToggle, ToggleRedrawsTheLiveViewWithRoughGround) {
    ChainView view;
    const auto state = golden::goldenStates()[0];
    golden::applyState(view, state);
    const QImage smooth = view.renderImage(golden::goldenSize());
    view.findChild<QCheckBox*>(QStringLiteral("frictionToggle"))->click();
    EXPECT_TRUE(view.currentFrame().frictionEnabled);
    const QImage rough = view.renderImage(golden::goldenSize());
    ASSERT_FALSE(smooth.isNull());
    EXPECT_NE(smooth, rough);
    // The hatching under the ground line (y = 320 + 5) is there only with friction.
    int darkSmooth = 0, darkRough = 0;
    for (int x = 20; x < golden::kWidth - 20; ++x) {
        darkSmooth += qGray(smooth.pixel(x, 325)) < 200;
        darkRough += qGray(rough.pixel(x, 325)) < 200;
    }
    EXPECT_EQ(darkSmooth, 0);
    EXPECT_GT(darkRough, 100);
}
