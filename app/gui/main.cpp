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
#include <cstring>
#include <initializer_list>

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

// The command line's options, shared by the full application and the display-less start that
// answers --help and --version.
struct CommandLine {
    QCommandLineParser parser;
    const QCommandLineOption preset{QStringLiteral("preset"),
                                    QStringLiteral("Start with the preset NAME (e.g. fig6b)."),
                                    QStringLiteral("NAME")};
    const QCommandLineOption runFor{
        QStringLiteral("run-for"),
        QStringLiteral("Run to τ = TAU at once (default with --screenshot: the preset's τ_end, "
                       "at most 1e5)."),
        QStringLiteral("TAU")};
    const QCommandLineOption screenshot{
        QStringLiteral("screenshot"),
        QStringLiteral("Run, write a PNG of the whole window to FILE and exit (draws offscreen "
                       "when there is no display)."),
        QStringLiteral("FILE.png")};
    const QCommandLineOption figures{
        QStringLiteral("export-figures"),
        QStringLiteral("With --screenshot: also write every plot (PNG, PDF, SVG) and the chain "
                       "view into DIR."),
        QStringLiteral("DIR")};
    const QCommandLineOption size{
        QStringLiteral("size"),
        QStringLiteral("With --screenshot: the window's size in pixels (default 1600x1000)."),
        QStringLiteral("WxH")};
    const QCommandLineOption presentation{
        QStringLiteral("presentation"),
        QStringLiteral("Start in presentation mode: large type and thick lines, full screen (with "
                       "--screenshot: at the --size).")};

    CommandLine() {
        parser.setApplicationDescription(QStringLiteral(
            "Explorer for a periodically driven chain of coupled Duffing oscillators"));
        parser.addHelpOption();
        parser.addVersionOption();
        parser.addPositionalArgument(
            QStringLiteral("file"),
            QStringLiteral("A session (.chainlab) or scenario (.json) to open (after --preset)."),
            QStringLiteral("[FILE]"));
        for (const QCommandLineOption* option :
             {&size, &figures, &preset, &runFor, &screenshot, &presentation})
            parser.addOption(*option);
    }
};

void nameApplication() {
    QCoreApplication::setOrganizationName(QStringLiteral("ChainLab"));
    QCoreApplication::setApplicationName(QStringLiteral("chainlab"));
    QCoreApplication::setApplicationVersion(QStringLiteral(CHAINLAB_VERSION_STRING));
}

// Whether an argument before "--" is one of `names`, alone or as name=value.
bool hasArgument(int argc, char** argv, std::initializer_list<const char*> names) {
    for (int i = 1; i < argc && std::strcmp(argv[i], "--") != 0; ++i) {
        for (const char* name : names) {
            const std::size_t length = std::strlen(name);
            if (std::strncmp(argv[i], name, length) == 0 &&
                (argv[i][length] == '\0' || argv[i][length] == '='))
                return true;
        }
    }
    return false;
}

// Qt's default platform needs an X11 or Wayland display; QT_QPA_PLATFORM or -platform choose
// another. Without any of them, opening the application aborts with a platform-plugin message.
bool platformAvailable(int argc, char** argv) {
    for (const char* variable : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"}) {
        if (!qEnvironmentVariableIsEmpty(variable)) return true;
    }
    return hasArgument(argc, argv, {"-platform"});
}

}  // namespace

int main(int argc, char** argv) {
    // Without a display, help and version are still answered (they need no window), a screenshot
    // is drawn offscreen, and anything else says what is missing instead of aborting in Qt.
    if (!platformAvailable(argc, argv)) {
        if (hasArgument(argc, argv, {"-h", "--help", "--help-all", "-v", "--version"})) {
            QCoreApplication core(argc, argv);
            nameApplication();
            CommandLine commandLine;
            commandLine.parser.process(core);  // prints and exits
            return 0;
        }
        if (!hasArgument(argc, argv, {"--screenshot"})) {
            std::fprintf(stderr,
                         "chainlab: no display to open the window on (DISPLAY and "
                         "WAYLAND_DISPLAY are not set). chainlab-cli runs without one; "
                         "chainlab --screenshot draws offscreen.\n");
            return 2;
        }
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    nameApplication();
    // The desktop entry's name: Wayland's app id, and what a shell matches the window to.
    QGuiApplication::setDesktopFileName(QStringLiteral("io.github.chainlab.ChainLab"));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/chainlab.svg")));

    CommandLine commandLine;
    QCommandLineParser& parser = commandLine.parser;
    const QCommandLineOption &preset = commandLine.preset, &runFor = commandLine.runFor,
                             &screenshot = commandLine.screenshot, &figures = commandLine.figures,
                             &size = commandLine.size, &presentation = commandLine.presentation;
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
    if (shooting && window.size() != shotSize) {
        // The layout keeps every control reachable down to a smallest size; a picture of another
        // size than asked for would be mistaken for one of that size.
        const QSize smallest = window.minimumSize();
        std::fprintf(stderr,
                     "chainlab: --size %dx%d: the window is at least %dx%d at this font size\n",
                     shotSize.width(), shotSize.height(), smallest.width(), smallest.height());
        return 2;
    }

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
