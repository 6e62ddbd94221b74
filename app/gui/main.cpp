// chainlab: the desktop explorer. `chainlab [FILE] [--preset NAME] [--run-for TAU]
// [--presentation] [--screenshot F.png [--size WxH]]` opens a session (.chainlab) or scenario
// (.json) file or a preset; with --screenshot it runs, writes a PNG of the whole window and exits
// (for docs, demos and tests; works with QT_QPA_PLATFORM=offscreen).
#include <QApplication>
#include <QCommandLineParser>
#include <QFontDatabase>
#include <QIcon>
#include <QMessageBox>
#include <QRegularExpression>
#include <QTimer>
#include <cstdio>

#include "MainWindow.hpp"
#include "ScreenshotRun.hpp"

namespace {

// DejaVu Sans carries every glyph the labels use (τ, Ω, α…, subscripts); prefer it so no text
// falls back to boxes, on a desktop and offscreen alike.
void chooseFont(QApplication& app) {
    const QStringList families = QFontDatabase::families();
    for (const char* name : {"DejaVu Sans", "Noto Sans", "Liberation Sans"}) {
        if (families.contains(QLatin1String(name))) {
            QFont font{QString::fromLatin1(name)};
            font.setPointSizeF(9.5);
            app.setFont(font);
            return;
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("ChainLab"));
    QApplication::setApplicationName(QStringLiteral("chainlab"));
    QApplication::setApplicationVersion(QStringLiteral(CHAINLAB_VERSION_STRING));
    // The desktop entry's name: Wayland's app id, and what a shell matches the window to.
    QGuiApplication::setDesktopFileName(QStringLiteral("io.github.chainlab.ChainLab"));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/chainlab.svg")));

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Explorer for a periodically driven chain of coupled Duffing oscillators"));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption preset(QStringLiteral("preset"),
                                    QStringLiteral("Start with the preset NAME (e.g. fig6b)."),
                                    QStringLiteral("NAME"));
    const QCommandLineOption runFor(
        QStringLiteral("run-for"),
        QStringLiteral("Run to τ = TAU at once (default with --screenshot: the preset's τ_end, "
                       "at most 1e5)."),
        QStringLiteral("TAU"));
    const QCommandLineOption screenshot(
        QStringLiteral("screenshot"),
        QStringLiteral("Run, write a PNG of the whole window to FILE and exit."),
        QStringLiteral("FILE.png"));
    const QCommandLineOption figures(
        QStringLiteral("export-figures"),
        QStringLiteral("With --screenshot: also write every plot (PNG, PDF, SVG) and the chain "
                       "view into DIR."),
        QStringLiteral("DIR"));
    const QCommandLineOption size(
        QStringLiteral("size"),
        QStringLiteral("With --screenshot: the window's size in pixels (default 1600x1000)."),
        QStringLiteral("WxH"));
    const QCommandLineOption presentation(
        QStringLiteral("presentation"),
        QStringLiteral("Start in presentation mode: large type and thick lines, full screen (with "
                       "--screenshot: at the --size)."));
    parser.addPositionalArgument(
        QStringLiteral("file"),
        QStringLiteral("A session (.chainlab) or scenario (.json) to open (after --preset)."),
        QStringLiteral("[FILE]"));
    parser.addOption(size);
    parser.addOption(figures);
    parser.addOption(preset);
    parser.addOption(runFor);
    parser.addOption(screenshot);
    parser.addOption(presentation);
    parser.process(app);

    double tau = -1.0;
    if (parser.isSet(runFor)) {
        bool ok = false;
        tau = parser.value(runFor).toDouble(&ok);
        if (!ok || !(tau > 0.0)) {
            std::fprintf(stderr, "chainlab: --run-for needs a positive number, got \"%s\"\n",
                         qPrintable(parser.value(runFor)));
            return 2;
        }
    }
    QSize shotSize(1600, 1000);
    if (parser.isSet(size)) {
        const QRegularExpressionMatch m =
            QRegularExpression(QStringLiteral("^(\\d{2,5})[xX](\\d{2,5})$"))
                .match(parser.value(size));
        if (!m.hasMatch() || !parser.isSet(screenshot)) {
            std::fprintf(
                stderr, "chainlab: --size needs WxH (e.g. 1280x720) and --screenshot, got \"%s\"\n",
                qPrintable(parser.value(size)));
            return 2;
        }
        shotSize = QSize(m.captured(1).toInt(), m.captured(2).toInt());
    }
    if (parser.positionalArguments().size() > 1) {
        std::fprintf(stderr, "chainlab: one file at most, got %lld\n",
                     static_cast<long long>(parser.positionalArguments().size()));
        return 2;
    }
    chooseFont(app);

    chainlab::ui::MainWindow::Options options;
    const bool shooting = parser.isSet(screenshot);
    if (shooting) {
        // A documentation run: no autosave, no remembered layout, no prompts.
        options.autosave = false;
        options.restoreLayout = false;
        options.confirmations = false;
    }
    chainlab::ui::MainWindow window(options);
    if (parser.isSet(preset)) {
        QString error;
        if (!window.loadPreset(parser.value(preset), &error)) {
            std::fprintf(stderr, "chainlab: %s\n", qPrintable(error));
            return 2;
        }
    }
    if (!parser.positionalArguments().isEmpty()) {
        const QString file = parser.positionalArguments().front();
        QString error;
        if (!window.openFile(file, &error)) {
            std::fprintf(stderr, "chainlab: %s: %s\n", qPrintable(file), qPrintable(error));
            if (shooting) return 2;
            // A file opened from the desktop: the window says why, over the default scenario.
            QTimer::singleShot(0, &window, [&window, file, error] {
                QMessageBox::warning(&window, QObject::tr("Open"),
                                     QObject::tr("%1:\n%2").arg(file, error));
            });
        }
    }
    // A screenshot is of the window at the size asked for, presenting or not.
    if (parser.isSet(presentation)) window.setPresentationMode(true, !shooting);
    if (shooting) window.resize(shotSize);
    if (!window.isFullScreen()) window.show();

    if (shooting) {
        auto* run =
            new chainlab::ui::ScreenshotRun(window, tau, parser.value(screenshot), 90.0, &window);
        run->setFiguresDirectory(parser.value(figures));
        QObject::connect(run, &chainlab::ui::ScreenshotRun::done, &app, [run](int code) {
            if (!run->message().isEmpty())
                std::fprintf(stderr, "chainlab: %s\n", qPrintable(run->message()));
            QCoreApplication::exit(code);
        });
        QTimer::singleShot(0, run, &chainlab::ui::ScreenshotRun::start);
    } else if (tau > 0.0) {
        QTimer::singleShot(0, &window, [&window, tau] {
            chainlab::Scenario s = window.controller().scenario();
            s.run.tauEnd = tau;
            window.openScenario(s);
            window.controller().run();
        });
    }
    return app.exec();
}
