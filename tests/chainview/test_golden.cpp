// Golden images of the chain view through the OSMesa host (llvmpipe, bit-identical run to run):
// fixed states rendered at 1280×360 and compared with tests/golden/<name>.png within
// ImageCompare.hpp's tolerance. CHAINLAB_UPDATE_GOLDEN=1 rewrites the references instead
// (tests/golden/README.md).
#include <gtest/gtest.h>

#include <QDir>
#include <QFileInfo>

#include "ChainView.hpp"
#include "GoldenStates.hpp"
#include "ImageCompare.hpp"

using namespace chainlab::ui;
using namespace chainlab::ui::golden;

namespace {

bool updating() {
    return qEnvironmentVariableIntValue("CHAINLAB_UPDATE_GOLDEN") == 1;
}

QString referencePath(const std::string& name) {
    return QDir(QStringLiteral(CHAINLAB_GOLDEN_DIR))
        .filePath(QString::fromStdString(name) + ".png");
}

QImage render(const GoldenState& state) {
    ChainView view(ChainView::Host::OSMesa);
    applyState(view, state);
    return view.renderImage(goldenSize());
}

class ChainViewGolden : public ::testing::TestWithParam<GoldenState> {};

}  // namespace

TEST_P(ChainViewGolden, OSMesaHostMatchesTheReference) {
    const GoldenState& state = GetParam();
    const QImage image = render(state);
    ASSERT_FALSE(image.isNull()) << "the OSMesa host rendered nothing";
    ASSERT_EQ(image.size(), goldenSize());
    const QString reference = referencePath(state.name);
    if (updating()) {
        ASSERT_TRUE(image.save(reference, "PNG")) << "cannot write " << reference.toStdString();
        std::printf("updated %s\n", qPrintable(reference));
        return;
    }
    const QImage expected(reference);
    ASSERT_FALSE(expected.isNull()) << "no reference " << reference.toStdString()
                                    << "; create it with CHAINLAB_UPDATE_GOLDEN=1 (see "
                                       "tests/golden/README.md)";
    const ImageDifference d = compareImages(image, expected);
    std::printf("%s: %s\n", state.name.c_str(), qPrintable(d.describe()));
    if (!d.matches()) {
        const QString actualPath =
            QFileInfo(QString::fromStdString(state.name) + ".actual.png").absoluteFilePath();
        const QString diffPath =
            QFileInfo(QString::fromStdString(state.name) + ".diff.png").absoluteFilePath();
        image.save(actualPath, "PNG");
        if (!d.diff.isNull()) d.diff.save(diffPath, "PNG");
        FAIL() << state.name << ": " << d.describe().toStdString()
               << "\n  rendered: " << actualPath.toStdString()
               << "\n  diff:     " << diffPath.toStdString()
               << "\n  reference: " << reference.toStdString();
    }
}

INSTANTIATE_TEST_SUITE_P(States, ChainViewGolden, ::testing::ValuesIn(goldenStates()),
                         [](const ::testing::TestParamInfo<GoldenState>& info) {
                             return info.param.name;
                         });

TEST(ChainViewOSMesa, TheComparisonTellsInPhaseFromAntiPhase) {
    // The tolerance is loose enough for hosts, tight enough to see a different regime.
    const auto states = goldenStates();
    const ImageDifference d = compareImages(render(states[0]), render(states[1]));
    EXPECT_FALSE(d.matches()) << d.describe().toStdString();
}

TEST(ChainViewOSMesa, RendersAreBitIdenticalRunToRun) {
    const GoldenState state = goldenStates()[1];
    const QImage first = render(state), second = render(state);
    ASSERT_FALSE(first.isNull());
    EXPECT_EQ(first, second);
}

TEST(ChainViewOSMesa, EachMassShowsItsPhaseColourWhereTheSceneSaysItIs) {
    // Independent of the references: the renderer puts the scene's blocks at their place.
    const GoldenState state = goldenStates()[1];  // n = 3 anti-phase
    const QImage image = render(state);
    ASSERT_FALSE(image.isNull());
    SceneStyle style;
    style.mu = state.friction.mu;
    style.eta = state.friction.eta;
    const ChainGeometry g =
        buildChainGeometry(state.frame, state.frame.amplitude, style, QSizeF(goldenSize()));
    for (std::size_t i = 0; i < g.massRects.size(); ++i) {
        // A point inside the block, clear of its outline and of its number.
        const QPointF p = g.massRects[i].topLeft() + QPointF(8, 8);
        const QColor got = image.pixelColor(p.toPoint()), want = g.massFill[i];
        EXPECT_LE(std::abs(got.red() - want.red()) + std::abs(got.green() - want.green()) +
                      std::abs(got.blue() - want.blue()),
                  6)
            << "mass " << i + 1;
    }
    // And the background is white away from the chain.
    EXPECT_EQ(image.pixelColor(goldenSize().width() / 2, 70), QColor(Qt::white));
}

TEST(ChainViewOSMesa, RendererIsMesaCoreProfileThroughOSMesa) {
    ChainView view(ChainView::Host::OSMesa);
    const QString info = view.rendererInfo();
    EXPECT_TRUE(info.contains(QStringLiteral("Core Profile"))) << info.toStdString();
    EXPECT_TRUE(info.contains(QStringLiteral("llvmpipe")) ||
                info.contains(QStringLiteral("softpipe")))
        << info.toStdString();
}
