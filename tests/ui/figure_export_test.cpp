// Figure export with a size and a resolution: the PNG has the pixels asked for and carries the
// resolution, the PDF's page and the SVG's size are the same physical size, every file appears
// whole (written beside the target and renamed) or not at all, and the size dialog converts
// units and remembers the choice.
#include <QDir>
#include <QFile>
#include <QImage>
#include <QRandomGenerator>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "FigureExportDialog.hpp"
#include "plots/FigureFile.hpp"
#include "plots/TimeSeriesPlot.hpp"
#include "ui_test_support.hpp"

using namespace chainlab;
using namespace chainlab::ui;

namespace {

// A plot with a visible curve, so that an export has something to show.
void drawSine(QCustomPlot& plot) {
    QVector<double> x, y;
    for (int k = 0; k <= 200; ++k) {
        x << k * 0.05;
        y << std::sin(k * 0.05);
    }
    plot.addGraph()->setData(x, y);
    plot.graph(0)->setPen(QPen(Qt::blue, 2.0));
    plot.xAxis->setRange(0, 10);
    plot.yAxis->setRange(-1.2, 1.2);
    plot.xAxis->setLabel(QStringLiteral("τ"));
}

QByteArray readAll(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// Numbers of the PDF's /MediaBox [x0 y0 x1 y1].
QList<double> mediaBox(const QByteArray& pdf) {
    const QRegularExpression box(
        QStringLiteral("/MediaBox\\s*\\[\\s*([-\\d.]+)\\s+([-\\d.]+)\\s+"
                       "([-\\d.]+)\\s+([-\\d.]+)\\s*\\]"));
    const QRegularExpressionMatch m = box.match(QString::fromLatin1(pdf));
    QList<double> numbers;
    if (m.hasMatch())
        for (int k = 1; k <= 4; ++k) numbers << m.captured(k).toDouble();
    return numbers;
}

// A plot of square dots, by LiveGraph or by QCPGraph itself: random positions, many on half and
// whole pixels and some past the axis rect's edges (clipped).
QImage drawDots(bool dotGraph, double size, bool antialiased) {
    QCustomPlot plot;
    plot.resize(400, 300);
    plot.xAxis->setRange(0, 1);
    plot.yAxis->setRange(0, 1);
    QRandomGenerator random(7);
    const QColor colours[] = {QColor(200, 30, 60), QColor(20, 120, 220), QColor(30, 160, 40)};
    for (const QColor& colour : colours) {
        QCPGraph* g =
            dotGraph ? new LiveGraph(plot.xAxis, plot.yAxis) : new QCPGraph(plot.xAxis, plot.yAxis);
        g->setLineStyle(QCPGraph::lsNone);
        g->setAdaptiveSampling(false);
        g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssSquare, colour, colour, size));
        g->setAntialiasedScatters(antialiased);
        QVector<double> x, y;
        for (int k = 0; k < 3000; ++k) {
            x << random.bounded(1.1) - 0.05;
            y << random.bounded(1.1) - 0.05;
        }
        std::sort(x.begin(), x.end());
        // Whole and half pixels of the 400-pixel-wide plot, roughly: the rule's edge cases.
        for (int k = 0; k < x.size(); k += 5) x[k] = std::round(x[k] * 800.0) / 800.0;
        g->setData(x, y, true);
    }
    return plot.toPixmap(400, 300).toImage();
}

// A plot of solid thin lines, by LiveGraph or by QCPGraph itself: dense oscillations (many
// segments per pixel column), NaN gaps, steps.
QImage drawLines(bool liveGraph, bool antialiased, double width) {
    QCustomPlot plot;
    plot.resize(400, 300);
    plot.setPlottingHint(QCP::phFastPolylines, true);
    if (!antialiased) plot.setNotAntialiasedElements(QCP::aePlottables);
    plot.xAxis->setRange(0, 10);
    plot.yAxis->setRange(-1.5, 1.5);
    const QColor colours[] = {QColor(200, 30, 60), QColor(20, 120, 220, 140)};
    for (int k = 0; k < 2; ++k) {
        QCPGraph* g = liveGraph ? new LiveGraph(plot.xAxis, plot.yAxis)
                                : new QCPGraph(plot.xAxis, plot.yAxis);
        QPen pen(colours[k], width);
        pen.setCosmetic(true);
        g->setPen(pen);
        if (k == 1) g->setLineStyle(QCPGraph::lsStepLeft);
        QVector<double> x, y;
        for (int j = 0; j < 4000; ++j) {
            x << -0.5 + 11.0 * j / 4000.0;
            y << (j % 700 == 3 || j % 700 == 4 ? qQNaN() : 1.4 * std::sin(0.11 * j + k));
        }
        g->setData(x, y, true);
    }
    // Through the paint buffers, as on screen (an export draws every line as a polyline).
    plot.show();
    if (!QTest::qWaitForWindowExposed(&plot)) return {};
    plot.replot(QCustomPlot::rpImmediateRefresh);
    return plot.grab().toImage();
}

// Closed translucent curves, by LiveCurve or by QCPCurve itself, through the paint buffers.
QImage drawCurves(bool liveCurve) {
    QCustomPlot plot;
    plot.resize(400, 300);
    plot.setNotAntialiasedElements(QCP::aePlottables);
    plot.xAxis->setRange(-1.6, 1.6);
    plot.yAxis->setRange(-1.6, 1.6);
    for (int k = 0; k < 8; ++k) {
        QCPCurve* c = liveCurve ? new LiveCurve(plot.xAxis, plot.yAxis)
                                : new QCPCurve(plot.xAxis, plot.yAxis);
        QPen pen(QColor(20, 120, 220, 40 + 25 * k), 1.0);
        pen.setCosmetic(true);
        c->setPen(pen);
        QVector<double> x, y;
        for (int j = 0; j < 300; ++j) {
            const double t = 0.05 * j + k;
            x << 1.5 * std::sin(1.3 * t);
            y << 1.5 * std::cos(2.1 * t);
        }
        c->setData(x, y);
    }
    plot.show();
    if (!QTest::qWaitForWindowExposed(&plot)) return {};
    plot.replot(QCustomPlot::rpImmediateRefresh);
    return plot.grab().toImage();
}

int nonWhitePixels(const QImage& image) {
    int count = 0;
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2)
            if (qGray(image.pixel(x, y)) < 200) ++count;
    return count;
}

}  // namespace

class FigureExportTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { testing::isolate(); }

    void pngHasThePixelsAndTheResolution() {
        QTemporaryDir dir;
        TimeSeriesPlot plot;
        drawSine(plot);
        const QString png = dir.filePath(QStringLiteral("series.png"));
        QString error;
        QVERIFY2(plot.exportTo(png, FigureSize{1200, 800, 300.0}, &error), qPrintable(error));
        const QImage image(png);
        QCOMPARE(image.size(), QSize(1200, 800));
        // 300 dots per inch = 300 / 0.0254 dots per metre.
        QCOMPARE(image.dotsPerMeterX(), 11811);
        QCOMPARE(image.dotsPerMeterY(), 11811);
        // The curve is drawn, and lines keep their point size: at 300 dpi a 2 pt line is
        // thicker in pixels than at 96 dpi, so more of the same-sized image is ink.
        const int inkAt300 = nonWhitePixels(image);
        QVERIFY(inkAt300 > 1000);
        const QString screen = dir.filePath(QStringLiteral("screen.png"));
        QVERIFY(plot.exportTo(screen, FigureSize{1200, 800, 96.0}, &error));
        const QImage at96(screen);
        QCOMPARE(at96.size(), QSize(1200, 800));
        QCOMPARE(at96.dotsPerMeterX(), 3780);  // 96 dpi
        QVERIFY2(inkAt300 > 2 * nonWhitePixels(at96),
                 qPrintable(QStringLiteral("%1 vs %2").arg(inkAt300).arg(nonWhitePixels(at96))));
    }

    // While a run streams in, a live plot draws its curves one pixel wide and without
    // antialiasing (the raster engine's fast path); when it stops, and in every export, at their
    // own width.
    void streamingLookIsCheapButExportsAndStoppedRunsAreNot() {
        QTemporaryDir dir;
        TimeSeriesPlot plot;
        drawSine(plot);
        QString error;
        const QString finished = dir.filePath(QStringLiteral("finished.png"));
        QVERIFY2(plot.exportTo(finished, FigureSize{800, 600, 96.0}, &error), qPrintable(error));
        plot.setLive(true);
        QCOMPARE(plot.graph(0)->pen().widthF(), 1.0);
        QVERIFY(plot.notAntialiasedElements().testFlag(QCP::aePlottables));
        const QString whileLive = dir.filePath(QStringLiteral("live.png"));
        QVERIFY2(plot.exportTo(whileLive, FigureSize{800, 600, 96.0}, &error), qPrintable(error));
        QCOMPARE(QImage(whileLive), QImage(finished));  // the export's look, not the stream's
        QCOMPARE(plot.graph(0)->pen().widthF(), 1.0);   // and back to it
        plot.setLive(false);
        QCOMPARE(plot.graph(0)->pen().widthF(), 2.0);
        QVERIFY(!plot.notAntialiasedElements().testFlag(QCP::aePlottables));
        // Presentation mode keeps its thick curves while live (a projector needs them).
        plot.setPresentation(true);
        plot.setLive(true);
        QCOMPARE(plot.graph(0)->pen().widthF(), 2.0);
    }

    // LiveGraph blits the squares of a streaming plot; the pixels must be QCPGraph's own.
    void blittedDotsAreTheRasterEnginesSquares() {
        for (double size : {2.0, 3.0, 4.0}) {
            const QImage own = drawDots(false, size, false);
            QVERIFY(nonWhitePixels(own) > 1000);
            QCOMPARE(drawDots(true, size, false), own);
            // Antialiased (a stopped run, an export): QCPGraph's drawing itself.
            QCOMPARE(drawDots(true, size, true), drawDots(false, size, true));
        }
    }

    // LiveGraph draws the thin lines of a streaming plot in one batch; the pixels must be
    // QCPGraph's own, gaps and translucent lines included.
    void batchedLinesAreQcpGraphsSegments() {
        for (double width : {1.0, 0.0}) {
            const QImage own = drawLines(false, false, width);
            QVERIFY(nonWhitePixels(own) > 1000);
            QCOMPARE(drawLines(true, false, width), own);
        }
        // Antialiased or wide (a stopped run, an export): QCPGraph's drawing itself.
        QCOMPARE(drawLines(true, true, 1.0), drawLines(false, true, 1.0));
        QCOMPARE(drawLines(true, false, 2.0), drawLines(false, false, 2.0));
    }

    void batchedCurvesAreQcpCurvesSegments() {
        const QImage own = drawCurves(false);
        QVERIFY(nonWhitePixels(own) > 1000);
        QCOMPARE(drawCurves(true), own);
    }

    // The slow flow's dots are drawn crisp, and blitted, only while the run streams.
    void dotGraphsAreCrispOnlyWhileStreaming() {
        TimeSeriesPlot plot;
        drawSine(plot);
        auto* dots = new LiveGraph(plot.xAxis, plot.yAxis);
        plot.setLive(true);
        QVERIFY(!dots->antialiasedScatters());
        plot.setLive(false);
        QVERIFY(dots->antialiasedScatters());
    }

    // A live plot paints one buffer where QCustomPlot would paint two (its overlay layer's own):
    // the same pixels on screen.
    void oneBufferPaintsWhatTwoDid() {
        TimeSeriesPlot plot;
        drawSine(plot);
        plot.resize(500, 350);
        plot.show();
        QVERIFY(QTest::qWaitForWindowExposed(&plot));
        QCPLayer* overlay = plot.layer(QStringLiteral("overlay"));
        QVERIFY(overlay != nullptr);
        QCOMPARE(overlay->mode(), QCPLayer::lmLogical);
        plot.replot(QCustomPlot::rpImmediateRefresh);
        const QImage shared = plot.grab().toImage();
        overlay->setMode(QCPLayer::lmBuffered);
        plot.replot(QCustomPlot::rpImmediateRefresh);
        QCOMPARE(plot.grab().toImage(), shared);
        QVERIFY(nonWhitePixels(shared) > 100);
    }

    void pdfAndSvgHaveThePhysicalSize() {
        QTemporaryDir dir;
        QCustomPlot plot;
        drawSine(plot);
        // 1200 × 800 px at 300 dpi: 4 × 2.667 inches = 288 × 192 points = 101.6 × 67.73 mm.
        const FigureSize size{1200, 800, 300.0};
        std::string message;
        const QString pdf = dir.filePath(QStringLiteral("f.pdf"));
        QVERIFY2(savePlotFigure(plot, size, pdf.toStdString(), &message), message.c_str());
        const QList<double> box = mediaBox(readAll(pdf));
        QCOMPARE(box.size(), 4);
        QVERIFY2(std::abs(box[2] - box[0] - 288.0) < 0.5, qPrintable(QString::number(box[2])));
        QVERIFY2(std::abs(box[3] - box[1] - 192.0) < 0.5, qPrintable(QString::number(box[3])));
        const QString svg = dir.filePath(QStringLiteral("f.svg"));
        QVERIFY2(savePlotFigure(plot, size, svg.toStdString(), &message), message.c_str());
        const QString text = QString::fromUtf8(readAll(svg));
        const QRegularExpressionMatch w =
            QRegularExpression(QStringLiteral("width=\"([\\d.]+)mm\"")).match(text);
        const QRegularExpressionMatch h =
            QRegularExpression(QStringLiteral("height=\"([\\d.]+)mm\"")).match(text);
        QVERIFY(w.hasMatch() && h.hasMatch());
        QVERIFY2(std::abs(w.captured(1).toDouble() - 101.6) < 0.3, qPrintable(w.captured(1)));
        QVERIFY2(std::abs(h.captured(1).toDouble() - 67.73) < 0.3, qPrintable(h.captured(1)));
    }

    void filesAppearWholeOrNotAtAll() {
        QTemporaryDir dir;
        QCustomPlot plot;
        drawSine(plot);
        std::string message;
        for (const char* name : {"a.png", "a.pdf", "a.svg"}) {
            const QString path = dir.filePath(QLatin1String(name));
            QFile old(path);
            QVERIFY(old.open(QIODevice::WriteOnly));
            old.write("old contents");
            old.close();
            QVERIFY2(
                savePlotFigure(plot, FigureSize{640, 480, 150.0}, path.toStdString(), &message),
                message.c_str());
            QVERIFY(!readAll(path).startsWith("old contents"));
        }
        QCOMPARE(QImage(dir.filePath(QStringLiteral("a.png"))).size(), QSize(640, 480));
        QVERIFY(readAll(dir.filePath(QStringLiteral("a.pdf"))).startsWith("%PDF"));
        // Nothing but the three figures: no temporary file is left beside them.
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 3);
        // Into a folder that does not exist: an error, and no file anywhere.
        const QString missing = dir.filePath(QStringLiteral("no/such/dir/f.png"));
        message.clear();
        QVERIFY(!savePlotFigure(plot, FigureSize{}, missing.toStdString(), &message));
        QVERIFY(!message.empty());
        QVERIFY(!QFile::exists(missing));
        QVERIFY(!savePlotFigure(plot, FigureSize{0, 800, 96.0}, dir.filePath("z.png").toStdString(),
                                &message));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 3);
    }

    void dialogConvertsUnitsAndRemembersTheSize() {
        {
            FigureExportDialog dialog;
            dialog.setFigureSize(FigureSize{1200, 800, 300.0});
            dialog.setUnit(FigureUnit::Centimetres);
            // 1200 px at 300 dpi = 4 in = 10.16 cm.
            const FigureSize same = dialog.figureSize();
            QCOMPARE(same.width, 1200);
            QCOMPARE(same.height, 800);
            dialog.setShownSize(8.0, 6.0);  // cm at 300 dpi: 945 × 709 px
            QCOMPARE(dialog.figureSize().width, 945);
            QCOMPARE(dialog.figureSize().height, 709);
            QVERIFY(dialog.summary().contains(QStringLiteral("945 × 709 px")));
            dialog.accept();
        }
        const FigureSize remembered = FigureExportDialog::remembered();
        QCOMPARE(remembered.width, 945);
        QCOMPARE(remembered.height, 709);
        QCOMPARE(remembered.dpi, 300.0);
        FigureExportDialog again;
        QCOMPARE(again.unit(), FigureUnit::Centimetres);
        QCOMPARE(again.figureSize().width, 945);
        again.setUnit(FigureUnit::Inches);
        QCOMPARE(again.figureSize().width, 945);
    }
};

QTEST_MAIN(FigureExportTest)
#include "figure_export_test.moc"
