// The chain view's PNG export of a chosen size and resolution: the file has exactly the pixels
// asked for, they are the pixels of a direct render of the same state at that size (the
// renderer is deterministic), it carries the resolution, it is written atomically, a bad size
// is refused naming the field; and the view's Export → PNG image… asks for the file and then
// for the size in the plots' figure dialog. The frame sequence: K frames of the stored trace
// of the chosen size, equal where the trace's state is the same and different where the chain
// moved, never over an existing file, a bad entry refused naming its field with nothing
// written, and a cancel leaving the folder as it was; from the view's Export menu through the
// sequence dialog, the size dialog and the progress dialog's Cancel.
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QLineEdit>
#include <QProgressDialog>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <cmath>

#include "FigureExportDialog.hpp"
#include "MainWindow.hpp"
#include "chainview/ChainView.hpp"
#include "files/Exporter.hpp"
#include "files/FrameSequence.hpp"
#include "files/FrameSequenceDialog.hpp"
#include "main_window_test_support.hpp"
#include "ui_test_support.hpp"

using namespace chainlab;
using namespace chainlab::ui;

namespace {

// A chain in motion, the same at every call.
ChainFrame movingFrame() {
    ChainFrame frame;
    frame.tau = 123.4;
    frame.x0 = 0.5;
    frame.X = {0.3, -0.25, 0.2};
    frame.V = {0.1, 0.4, -0.3};
    frame.phase = {0.3, 3.0, 2.1};
    frame.amplitude = {0.36, 0.27, 0.25};
    return frame;
}

QImage rgb(const QImage& image) {
    return image.convertToFormat(QImage::Format_RGB32);
}

int filesIn(const QString& dir) {
    return static_cast<int>(QDir(dir).entryList(QDir::Files | QDir::Hidden).size());
}

// A stored trace of harmonic motion sampled at whole τ from 0 to 100: each τ gets the sample
// nearest it, as the main window's trace gives.
constexpr double kOmega = 2.074;
ChainView::FrameSource storedTrace() {
    return [](double tau, ChainFrame& frame) {
        if (!(tau >= -0.5 && tau <= 100.5)) return false;
        const double t = std::round(tau);
        const std::vector<double> amplitude{0.36, 0.27, 0.25}, phase{0.4, 5.8, 3.3};
        frame = ChainFrame{};
        frame.tau = t;
        frame.x0 = 0.5 * std::cos(kOmega * t);
        frame.amplitude.push_back(0.5);
        for (std::size_t i = 0; i < amplitude.size(); ++i) {
            frame.X.push_back(amplitude[i] * std::cos(kOmega * t + phase[i]));
            frame.V.push_back(-amplitude[i] * kOmega * std::sin(kOmega * t + phase[i]));
            frame.amplitude.push_back(amplitude[i]);
        }
        frame.phase = phase;
        return true;
    };
}

FrameSequence sequenceInto(const QString& folder, double from, double to, int frames) {
    FrameSequence s;
    s.folder = folder;
    s.tauFrom = from;
    s.tauTo = to;
    s.frames = frames;
    s.size = FigureSize{320, 120, 96.0};
    return s;
}

QStringList pngsIn(const QString& dir) {
    return QDir(dir).entryList({QStringLiteral("*.png")}, QDir::Files, QDir::Name);
}

}  // namespace

class ChainViewExportTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { testing::isolate(); }

    void exportHasTheChosenSizeAndTheDirectRendersPixels() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        ChainView view;
        view.resize(640, 240);
        view.showFrame(movingFrame());
        const QString path = dir.filePath(QStringLiteral("chain.png"));
        QString error;
        QVERIFY2(exportChainViewPng(view, path, FigureSize{1920, 1080, 96.0}, &error),
                 qPrintable(error));
        const QImage exported(path);
        QCOMPARE(exported.size(), QSize(1920, 1080));
        const QImage direct = view.renderImage(QSize(1920, 1080));
        QCOMPARE(direct.size(), QSize(1920, 1080));
        QVERIFY2(rgb(exported) == rgb(direct), "the export differs from a direct render");
        QCOMPARE(exported.dotsPerMeterX(), 3780);  // 96 dpi

        // 300 dpi: the same pixels laid out as 6.4 × 3.6 inches at 96 dpi (larger type), and
        // the file says 300 dpi.
        const QString sharp = dir.filePath(QStringLiteral("chain-300.png"));
        QVERIFY2(exportChainViewPng(view, sharp, FigureSize{1920, 1080, 300.0}, &error),
                 qPrintable(error));
        const QImage printed(sharp);
        QCOMPARE(printed.size(), QSize(1920, 1080));
        QCOMPARE(printed.dotsPerMeterX(), static_cast<int>(std::lround(300.0 / 0.0254)));
        QVERIFY(rgb(printed) == rgb(view.renderImage(QSize(1920, 1080), 300.0)));
        QVERIFY2(rgb(printed) != rgb(exported), "the resolution does not change the layout");

        // Over an old file: replaced whole, nothing left beside it.
        QVERIFY(exportChainViewPng(view, path, FigureSize{800, 240, 96.0}, &error));
        QCOMPARE(QImage(path).size(), QSize(800, 240));
        QCOMPARE(filesIn(dir.path()), 2);
    }

    void aBadSizeIsRefusedNamingTheField() {
        QTemporaryDir dir;
        ChainView view;
        view.showFrame(movingFrame());
        const QString path = dir.filePath(QStringLiteral("bad.png"));
        struct Case {
            FigureSize size;
            const char* field;
        };
        for (const Case& c :
             {Case{{0, 1080, 96.0}, "width"}, Case{{-5, 1080, 96.0}, "width"},
              Case{{1920, 0, 96.0}, "height"}, Case{{1920, 40000, 96.0}, "height"},
              Case{{1920, 1080, 0.0}, "resolution"}, Case{{1920, 1080, NAN}, "resolution"}}) {
            QString error;
            QVERIFY(!exportChainViewPng(view, path, c.size, &error));
            QVERIFY2(error.startsWith(QLatin1String(c.field)), qPrintable(error));
            QVERIFY2(error.contains(QString::number(c.size.width)) ||
                         error.contains(QString::number(c.size.height)) ||
                         error.contains(QLatin1String("dpi")),
                     qPrintable(error));
        }
        QCOMPARE(filesIn(dir.path()), 0);
        // Into a folder that does not exist: an error, no file.
        QString error;
        QVERIFY(!exportChainViewPng(view, dir.filePath(QStringLiteral("no/such/c.png")),
                                    FigureSize{320, 120, 96.0}, &error));
        QVERIFY(!error.isEmpty());
    }

    // Seven frames from τ = 10 to 11.2 of a trace sampled at whole τ: the first three show
    // the sample at τ = 10, the last four the one at τ = 11.
    void aSequenceHasItsFramesOfTheChosenSize() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        ChainView view;
        view.resize(640, 240);
        view.setReplaySource(storedTrace(), 0.0, 100.0);
        QStringList written;
        QString error;
        QList<int> progress;
        const auto outcome = exportFrameSequence(
            view, sequenceInto(dir.path(), 10.0, 11.2, 7),
            [&](int done, int total) {
                progress << done;
                return total == 7;
            },
            &written, &error);
        QVERIFY2(outcome == SequenceOutcome::Written, qPrintable(error));
        QCOMPARE(progress, QList<int>({0, 1, 2, 3, 4, 5, 6, 7}));
        QStringList names;
        for (int k = 0; k < 7; ++k)
            names << QStringLiteral("chain-frame-%1.png").arg(k, 5, 10, QChar('0'));
        QCOMPARE(pngsIn(dir.path()), names);
        QCOMPARE(filesIn(dir.path()), 7);  // no temporary file left beside them
        QCOMPARE(written.size(), 7);
        std::vector<QImage> frames;
        for (const QString& name : names) {
            frames.push_back(QImage(QDir(dir.path()).filePath(name)));
            QCOMPARE(frames.back().size(), QSize(320, 120));
        }
        QVERIFY2(rgb(frames[0]) == rgb(frames[1]) && rgb(frames[1]) == rgb(frames[2]),
                 "frames of one stored state differ");
        QVERIFY2(rgb(frames[3]) == rgb(frames[6]), "frames of one stored state differ");
        QVERIFY2(rgb(frames[2]) != rgb(frames[3]), "the chain moved, the frames did not");
        QCOMPARE(view.playback(), ChainView::Playback::Live);  // the view as it was

        // Again into the same folder: a fresh name pattern, the first frames untouched.
        const QByteArray firstBytes = [&] {
            QFile f(QDir(dir.path()).filePath(names[0]));
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        }();
        FrameSequence sharp = sequenceInto(dir.path(), 40.0, 41.0, 2);
        sharp.size = FigureSize{200, 80, 150.0};
        QCOMPARE(exportFrameSequence(view, sharp, nullptr, &written, &error),
                 SequenceOutcome::Written);
        QCOMPARE(QFileInfo(written.front()).fileName(), QStringLiteral("chain-frame-2-00000.png"));
        QCOMPARE(filesIn(dir.path()), 9);
        const QImage again(written.back());
        QCOMPARE(again.size(), QSize(200, 80));
        QCOMPARE(again.dotsPerMeterX(), static_cast<int>(std::lround(150.0 / 0.0254)));
        QFile first(QDir(dir.path()).filePath(names[0]));
        QVERIFY(first.open(QIODevice::ReadOnly));
        QCOMPARE(first.readAll(), firstBytes);
    }

    void aBadSequenceIsRefusedNamingTheField() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        ChainView view;
        view.showFrame(movingFrame());
        QString error;
        // No stored trace yet.
        QCOMPARE(
            exportFrameSequence(view, sequenceInto(dir.path(), 0, 1, 2), nullptr, nullptr, &error),
            SequenceOutcome::Failed);
        QVERIFY2(error.startsWith(QLatin1String("Trace:")), qPrintable(error));
        view.setReplaySource(storedTrace(), 0.0, 100.0);
        QFile plain(dir.filePath(QStringLiteral("plain.txt")));
        QVERIFY(plain.open(QIODevice::WriteOnly));
        plain.close();
        struct Case {
            FrameSequence sequence;
            QString starts;
        };
        FrameSequence tooLarge = sequenceInto(dir.path(), 0, 1, 2);
        tooLarge.size.width = 0;
        const QList<Case> cases{
            {sequenceInto(dir.path(), 0, 1, 0),
             QStringLiteral("Frame count: must be between 1 and 10000")},
            {sequenceInto(dir.path(), 0, 1, 10001),
             QStringLiteral("Frame count: must be between 1 and 10000")},
            {sequenceInto(dir.path(), -5, 1, 3), QStringLiteral("From τ: -5 is outside")},
            {sequenceInto(dir.path(), 0, 130, 3), QStringLiteral("To τ: 130 is outside")},
            {sequenceInto(dir.path(), 20, 10, 3), QStringLiteral("To τ: 10 is before")},
            {tooLarge, QStringLiteral("width:")},
            {sequenceInto(dir.filePath(QStringLiteral("no/such")), 0, 1, 3),
             QStringLiteral("Folder: does not exist: ") + dir.filePath(QStringLiteral("no/such"))},
            {sequenceInto(plain.fileName(), 0, 1, 3),
             QStringLiteral("Folder: not a folder: ") + plain.fileName()},
        };
        for (const Case& c : cases) {
            QCOMPARE(exportFrameSequence(view, c.sequence, nullptr, nullptr, &error),
                     SequenceOutcome::Failed);
            QVERIFY2(error.startsWith(c.starts),
                     qPrintable(error + " (expected " + c.starts + ")"));
        }
        // Even root cannot write into /proc.
        if (QFileInfo(QStringLiteral("/proc")).isDir()) {
            QCOMPARE(exportFrameSequence(view, sequenceInto(QStringLiteral("/proc"), 0, 1, 2),
                                         nullptr, nullptr, &error),
                     SequenceOutcome::Failed);
            QCOMPARE(error, QStringLiteral("Folder: not writable: /proc"));
        }
        QCOMPARE(filesIn(dir.path()), 1);  // plain.txt alone
        // The view still draws.
        QCOMPARE(view.renderImage(QSize(320, 120)).size(), QSize(320, 120));
    }

    void aCancelledSequenceLeavesTheFolderAsItWas() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        ChainView view;
        view.setReplaySource(storedTrace(), 0.0, 100.0);
        QString error;
        QStringList written{QStringLiteral("untouched")};
        int asked = 0, writtenWhenCancelled = -1;
        const auto outcome = exportFrameSequence(
            view, sequenceInto(dir.path(), 0.0, 50.0, 20),
            [&](int done, int) {
                ++asked;
                if (done < 3) return true;
                writtenWhenCancelled = filesIn(dir.path());
                return false;
            },
            &written, &error);
        QCOMPARE(outcome, SequenceOutcome::Cancelled);
        QCOMPARE(asked, 4);
        QCOMPARE(writtenWhenCancelled, 3);
        QCOMPARE(filesIn(dir.path()), 0);
        QCOMPARE(written, QStringList{QStringLiteral("untouched")});
    }

    // Export → PNG image… in the main window: the file dialog, then the figure size dialog;
    // the PNG has the size chosen there.
    void theViewsMenuAsksForTheFileAndTheSize() {
        QTemporaryDir dir;
        MainWindow w(testing::quietWindowOptions());
        w.resize(1280, 720);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.chainView()->showFrame(movingFrame());
        const QString path = dir.filePath(QStringLiteral("from-menu.png"));
        QStringList seen, chosen;
        QTimer answer;
        answer.setInterval(20);
        connect(&answer, &QTimer::timeout, this, [&] {
            QWidget* modal = QApplication::activeModalWidget();
            if (auto* files = qobject_cast<QFileDialog*>(modal)) {
                // Typed into the name field and accepted at once: the dialog's own initial
                // name ("chain-view.png") is put there again when its folder has loaded, on a
                // thread of its own, so a selectFile() may be overwritten before the accept.
                auto* name = files->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
                if (name) {
                    name->setText(path);
                } else {
                    files->selectFile(path);
                }
                chosen = files->selectedFiles();
                seen << QStringLiteral("file");
                static_cast<QDialog*>(files)->accept();  // QFileDialog::accept, protected
            } else if (auto* size = qobject_cast<FigureExportDialog*>(modal)) {
                seen << QStringLiteral("size");
                size->setUnit(FigureUnit::Pixels);
                size->setFigureSize(FigureSize{1600, 480, 150.0});
                size->accept();
            }
        });
        answer.start();
        auto* png = w.chainView()->findChild<QAction*>(QStringLiteral("exportPng"));
        QVERIFY(png);
        png->trigger();
        answer.stop();
        QCOMPARE(seen, QStringList({QStringLiteral("file"), QStringLiteral("size")}));
        QCOMPARE(chosen, QStringList{path});
        const QImage image(path);
        QCOMPARE(image.size(), QSize(1600, 480));
        QCOMPARE(image.dotsPerMeterX(), static_cast<int>(std::lround(150.0 / 0.0254)));
        QVERIFY(rgb(image) == rgb(w.chainView()->renderImage(QSize(1600, 480), 150.0)));
    }

    // Export → Frame sequence… in the main window after a short run: the sequence dialog
    // (a folder that does not exist refused at its foot, the dialog left open), the size
    // dialog, the frames; then a long sequence cancelled in the progress dialog, which leaves
    // no frame of it.
    void theViewsMenuWritesAndCancelsASequence() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        MainWindow w(testing::quietWindowOptions());
        w.resize(1280, 720);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.controller().step();
        QTRY_VERIFY_WITH_TIMEOUT(!w.controller().isRunning(), 20000);
        QApplication::processEvents();
        ChainView* view = w.chainView();
        QVERIFY(view->hasReplaySource());
        QVERIFY(view->replayLastTau() > view->replayFirstTau());
        auto* action = view->findChild<QAction*>(QStringLiteral("exportSequence"));
        QVERIFY(action && action->isEnabled());

        int frames = 3;
        QStringList seen;
        QString refusal;
        bool cancelled = false;
        QTimer answer;
        answer.setInterval(20);
        connect(&answer, &QTimer::timeout, this, [&] {
            QWidget* modal = QApplication::activeModalWidget();
            if (auto* sequence = qobject_cast<FrameSequenceDialog*>(modal)) {
                if (seen.isEmpty()) {
                    seen << QStringLiteral("sequence");
                    sequence->setFolder(dir.filePath(QStringLiteral("missing")));
                    sequence->accept();  // refused: stays open
                    refusal = sequence->problem();
                    if (sequence->isVisible()) seen << QStringLiteral("refused");
                    return;
                }
                seen << QStringLiteral("sequence");
                sequence->setFolder(dir.path());
                sequence->setRange(view->replayFirstTau(), view->replayLastTau());
                sequence->setFrames(frames);
                sequence->accept();
            } else if (auto* size = qobject_cast<FigureExportDialog*>(modal)) {
                seen << QStringLiteral("size");
                size->setUnit(FigureUnit::Pixels);
                size->setFigureSize(FigureSize{320, 180, 96.0});
                size->accept();
            } else if (auto* progress =
                           w.findChild<QProgressDialog*>(QStringLiteral("sequenceProgress"))) {
                if (frames > 3 && !cancelled && filesIn(dir.path()) >= 4) {
                    cancelled = true;
                    progress->cancel();
                }
            }
        });
        answer.start();
        action->trigger();
        QCOMPARE(seen, QStringList({QStringLiteral("sequence"), QStringLiteral("refused"),
                                    QStringLiteral("sequence"), QStringLiteral("size")}));
        QVERIFY2(refusal.startsWith(QLatin1String("Folder: does not exist: ")),
                 qPrintable(refusal));
        QCOMPARE(pngsIn(dir.path()), QStringList({QStringLiteral("chain-frame-00000.png"),
                                                  QStringLiteral("chain-frame-00001.png"),
                                                  QStringLiteral("chain-frame-00002.png")}));
        for (const QString& name : pngsIn(dir.path()))
            QCOMPARE(QImage(QDir(dir.path()).filePath(name)).size(), QSize(320, 180));

        // A long one, cancelled once a frame of it is written.
        frames = 2000;
        seen = QStringList{QStringLiteral("sequence")};
        action->trigger();
        answer.stop();
        QVERIFY(cancelled);
        QCOMPARE(filesIn(dir.path()), 3);  // the first sequence alone
        QVERIFY(w.isVisible() && view->hasReplaySource());
    }
};

QTEST_MAIN(ChainViewExportTest)
#include "chainview_export_test.moc"
