// The chain view's PNG export of a chosen size and resolution: the file has exactly the pixels
// asked for, they are the pixels of a direct render of the same state at that size (the
// renderer is deterministic), it carries the resolution, it is written atomically, a bad size
// is refused naming the field; and the view's Export → PNG image… asks for the file and then
// for the size in the plots' figure dialog.
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QImage>
#include <QLineEdit>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <cmath>

#include "FigureExportDialog.hpp"
#include "MainWindow.hpp"
#include "chainview/ChainView.hpp"
#include "files/Exporter.hpp"
#include "ui_test_support.hpp"

using namespace chainlab;
using namespace chainlab::ui;

namespace {

MainWindow::Options options() {
    MainWindow::Options o;
    o.autosave = false;
    o.restoreLayout = false;
    o.confirmations = false;
    return o;
}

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

    // Export → PNG image… in the main window: the file dialog, then the figure size dialog;
    // the PNG has the size chosen there.
    void theViewsMenuAsksForTheFileAndTheSize() {
        QTemporaryDir dir;
        MainWindow w(options());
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
};

QTEST_MAIN(ChainViewExportTest)
#include "chainview_export_test.moc"
