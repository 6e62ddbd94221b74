// chainlab-cli section, bifurcation and spectrum --png end to end: the figure is written at the
// asked size, the data is drawn in its colours (beyond what the legend alone shows), the two
// branches of a Duffing oscillator's hysteresis loop are both drawn, and bad figure options are
// refused before the run, naming the option, with nothing written.
#include <QColor>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "chainlab/files/atomic_file.hpp"
#include "cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;
using FigureCli = chainlab::clitest::CliTest;
using chainlab::clitest::Result;

// The Okabe–Ito colours of ui/Palette.cpp: oscillators 1, 2, 3 of a short chain; the
// bifurcation diagram draws up in the first and down in the second.
const QColor kFirst(0, 114, 178), kSecond(213, 94, 0), kThird(0, 158, 115);

bool near(QRgb pixel, const QColor& colour, int tolerance) {
    return std::abs(qRed(pixel) - colour.red()) <= tolerance &&
           std::abs(qGreen(pixel) - colour.green()) <= tolerance &&
           std::abs(qBlue(pixel) - colour.blue()) <= tolerance;
}

int countNear(const QImage& image, const QColor& colour, int tolerance = 24) {
    int count = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) count += near(image.pixel(x, y), colour, tolerance);
    }
    return count;
}

QImage load(const std::string& path) {
    return QImage(QString::fromStdString(path)).convertToFormat(QImage::Format_RGB32);
}

// Columns of the image with a pixel of `a` and one of `b` at least `gap` rows apart: at one
// parameter value, two branches far apart (the legend's marks, stacked close, do not count).
int columnsWithBothFarApart(const QImage& image, const QColor& a, const QColor& b, int gap) {
    int columns = 0;
    for (int x = 0; x < image.width(); ++x) {
        int aLow = image.height(), aHigh = -1, bLow = image.height(), bHigh = -1;
        for (int y = 0; y < image.height(); ++y) {
            const QRgb p = image.pixel(x, y);
            if (near(p, a, 24)) aLow = std::min(aLow, y), aHigh = std::max(aHigh, y);
            if (near(p, b, 24)) bLow = std::min(bLow, y), bHigh = std::max(bHigh, y);
        }
        if (aHigh < 0 || bHigh < 0) continue;
        if (bLow - aHigh >= gap || aLow - bHigh >= gap) ++columns;
    }
    return columns;
}

// The n = 1 Duffing oscillator of tests/analysis/bifurcation_test.cpp (α = β = 1, γ = 0.05,
// a0 = 0.03): its harmonic-balance folds are at Ω ≈ 1.084 and 1.170.
const char* kSingleDuffing = R"({"schema": 1, "title": "single Duffing oscillator",
  "chain": {"n": 1, "links": {"alpha_left": [1], "alpha_right": [0], "beta_left": [1],
            "beta_right": [0], "gamma_left": [0.05], "gamma_right": [0]}},
  "excitation": {"a0": 0.03, "Omega": 1.0}, "initial": {"X0": 0}})";

// The colour of event marks on continuation figures (ui/sweep/SweepFigures.cpp).
const QColor kMark(200, 0, 60);

TEST_F(FigureCli, ContinuePngMarksTheLocatedFolds) {
    // The slow flow's branch through the hysteresis band turns at two folds: two lettered
    // marks on the one oscillator's curve, drawn in the marks' colour (discs of 7 px and the
    // letters LP), none without the events.
    ASSERT_TRUE(chainlab::writeFileAtomically(path("duffing.in"), kSingleDuffing));
    const std::string base = "continue --scenario " + path("duffing.in") + " --param Omega ";
    Result r = run(base + "--from 0.5 --to 1.5 --png " + path("folds.png"));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("2 event marks"), std::string::npos) << r.out;
    const QImage folds = load(path("folds.png"));
    ASSERT_EQ(folds.size(), QSize(900, 600));
    EXPECT_GT(countNear(folds, kFirst), 200);  // the branch
    EXPECT_GT(countNear(folds, kMark, 30), 2 * 30);
    // Below the band the branch has no event: no mark.
    r = run(base + "--from 0.5 --to 0.9 --png " + path("none.png"));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("0 event marks"), std::string::npos) << r.out;
    EXPECT_EQ(countNear(load(path("none.png")), kMark, 30), 0);
}

TEST_F(FigureCli, SectionPngHasTheSizeAndTheChosenOscillatorsPoints) {
    // No transient: the points spread along the approach to the orbit, not one dot per class.
    const std::string spread = "section --transient-periods 0 --periods 120 --quiet --png ";
    Result r = run(spread + path("all.png"));
    ASSERT_EQ(r.code, 0) << r.err;
    const QImage all = load(path("all.png"));
    ASSERT_EQ(all.size(), QSize(900, 600));  // the default
    // Every oscillator of the basic n = 3 chain, each far beyond its legend mark (~30 px).
    for (const QColor& c : {kFirst, kSecond, kThird})
        EXPECT_GT(countNear(all, c), 1000) << c.name().toStdString();

    r = run(spread + path("two.png") + " --png-size 640x480 --oscillators 2");
    ASSERT_EQ(r.code, 0) << r.err;
    const QImage two = load(path("two.png"));
    ASSERT_EQ(two.size(), QSize(640, 480));
    EXPECT_GT(countNear(two, kSecond), 500);
    EXPECT_EQ(countNear(two, kFirst), 0);  // not drawn, not in the legend
    EXPECT_EQ(countNear(two, kThird), 0);
    EXPECT_EQ(files(), 2u);  // the PNGs and nothing beside them (no .part files)
}

TEST_F(FigureCli, SvgPdfAndStandardOutputByTheFileName) {
    const std::string spread =
        "section --transient-periods 0 --periods 120 --quiet --oscillators 2 --png-size 640x480 "
        "--png ";
    Result r = run(spread + path("two.svg"));
    ASSERT_EQ(r.code, 0) << r.err;
    // Drawing the SVG's text needs the fonts of a GUI application (offscreen).
    static int argc = 1;
    static char name[] = "cli_figure_tests";
    static char* argv[] = {name, nullptr};
    static QGuiApplication application(argc, argv);
    QSvgRenderer svg(QString::fromStdString(path("two.svg")));
    ASSERT_TRUE(svg.isValid());
    EXPECT_EQ(svg.viewBox(), QRect(0, 0, 640, 480));
    QImage drawn(640, 480, QImage::Format_RGB32);
    drawn.fill(Qt::white);
    QPainter painter(&drawn);
    svg.render(&painter);
    painter.end();
    EXPECT_GT(countNear(drawn, kSecond), 500);  // the same points as the PNG's, as vectors
    EXPECT_EQ(countNear(drawn, kFirst), 0);

    r = run(spread + path("two.pdf"));
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string pdf = read("two.pdf");
    EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
    EXPECT_NE(pdf.find("%%EOF", pdf.size() - 16), std::string::npos);

    r = run(spread + "-");
    ASSERT_EQ(r.code, 0) << r.err;
    QImage piped;
    ASSERT_TRUE(piped.loadFromData(reinterpret_cast<const uchar*>(r.out.data()),
                                   static_cast<int>(r.out.size()), "PNG"));
    EXPECT_EQ(piped.size(), QSize(640, 480));
    EXPECT_GT(countNear(piped.convertToFormat(QImage::Format_RGB32), kSecond), 500);
    EXPECT_EQ(files(), 2u);  // the SVG and the PDF, no .part files, no file named "-"
}

TEST_F(FigureCli, BifurcationPngDrawsBothBranchesOfTheHysteresisLoop) {
    ASSERT_TRUE(chainlab::writeFileAtomically(path("duffing.in"), kSingleDuffing));
    const std::string base = "bifurcation --scenario " + path("duffing.in") +
                             " --param Omega --step 0.01 --transient-periods 120 --periods 8 "
                             "--quiet ";
    Result r = run(base + "--from 1.0 --to 1.26 --png " + path("loop.png"));
    ASSERT_EQ(r.code, 0) << r.err;
    const QImage loop = load(path("loop.png"));
    ASSERT_EQ(loop.size(), QSize(900, 600));
    EXPECT_GT(countNear(loop, kFirst), 200);   // up
    EXPECT_GT(countNear(loop, kSecond), 200);  // down
    // Inside the band (Ω ≈ 1.09..1.17, nine values) up rides the resonant branch and down the
    // small one: the two colours a fifth of the figure apart at the same Ω.
    const int apart = columnsWithBothFarApart(loop, kFirst, kSecond, 120);
    EXPECT_GE(apart, 20);
    // Above the band the branches agree: no value shows two.
    r = run(base + "--from 1.19 --to 1.26 --png " + path("above.png"));
    ASSERT_EQ(r.code, 0) << r.err;
    const QImage above = load(path("above.png"));
    EXPECT_GT(countNear(above, kSecond), 100);
    EXPECT_EQ(columnsWithBothFarApart(above, kFirst, kSecond, 120), 0);
    // One direction: one colour beyond the legend's.
    r = run(base + "--from 1.0 --to 1.26 --direction up --png " + path("up.png") +
            " --png-size 1200x800");
    ASSERT_EQ(r.code, 0) << r.err;
    const QImage up = load(path("up.png"));
    ASSERT_EQ(up.size(), QSize(1200, 800));
    EXPECT_GT(countNear(up, kFirst), 200);
    EXPECT_EQ(countNear(up, kSecond), 0);
}

TEST_F(FigureCli, SpectrumPngDrawsTheChosenOscillatorOnALogAxis) {
    const Result r = run("spectrum --periods 20 --oscillators last --png " + path("s.png") +
                         " --png-size 800x500");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(r.out.empty()) << "no CSV on stdout when a PNG is asked for";
    const QImage s = load(path("s.png"));
    ASSERT_EQ(s.size(), QSize(800, 500));
    EXPECT_GT(countNear(s, kThird), 400);  // X_3's line across the ten harmonics
    EXPECT_EQ(countNear(s, kFirst), 0);
    EXPECT_GT(countNear(s, QColor(120, 120, 120), 8), 100);  // the dotted kΩ markers
}

TEST_F(FigureCli, BadFigureOptionsAreRefusedBeforeTheRunNamingTheOption) {
    const std::string missing = path("no/such/dir/f.png");
    const std::string csv = " --csv " + path("b.csv");
    const struct {
        std::string args, option;
    } cases[] = {
        {"section --png " + missing, "--png:"},
        {"section --png " + path("s.png") + " --png-size 10x10", "--png-size:"},
        {"section --png " + path("s.png") + " --png-size big", "--png-size:"},
        {"section --oscillators 2 --csv " + path("s.csv"), "--oscillators:"},
        {"section --png " + path("s.png") + " --oscillators 4", "--oscillators:"},
        {"bifurcation --param Omega --from 1 --to 1.1 --step 0.05 --png " + missing + csv,
         "--png:"},
        {"bifurcation --param Omega --from 1 --to 1.1 --step 0.05 --png-size 300x200" + csv,
         "--png-size:"},
        {"spectrum --png " + missing + " --csv " + path("sp.csv"), "--png:"},
    };
    for (const auto& c : cases) {
        const Result r = run(c.args);
        EXPECT_EQ(r.code, 2) << c.args;
        EXPECT_NE(r.err.find(c.option), std::string::npos) << c.args << "\n" << r.err;
        EXPECT_TRUE(r.out.empty()) << c.args;  // refused before the run: no summary,
        EXPECT_EQ(r.err.find("cells"), std::string::npos) << r.err;  // no progress
        EXPECT_EQ(files(), 0u) << c.args;  // and nothing written, no partial PNG
    }
}

TEST_F(FigureCli, AMissingFigurePluginIsReportedBeforeTheRun) {
    // A copy of the CLI with no plugin beside it (nor installed relative to it).
    const fs::path lonely = dir / "bin" / "chainlab-cli";
    fs::create_directories(lonely.parent_path());
    fs::copy_file(CHAINLAB_CLI, lonely);
    const std::string command = "env -u CHAINLAB_FIGURES_PLUGIN " + lonely.string() +
                                " bifurcation --param Omega --from 1 --to 1.1 --step 0.05 --csv " +
                                path("b.csv") + " --png " + path("b.png") + " 2>" + path("err.txt");
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2);
    const std::string err = read("err.txt");
    EXPECT_NE(err.find("--png: the figure plugin chainlab-figures"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(path("b.csv")));  // the run did not start
    EXPECT_FALSE(fs::exists(path("b.png")));
}

}  // namespace
