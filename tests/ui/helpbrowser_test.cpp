// The help window on the offscreen platform: F1 opens the manual (compiled-in Markdown) with its
// title; F1 context help maps every dock to the manual's section about it; every "Manual §n"
// a tooltip cites and every link of the manual and the teaching guide leads to a heading.
#include <QAction>
#include <QDockWidget>
#include <QFile>
#include <QMenuBar>
#include <QRegularExpression>
#include <QScrollBar>
#include <QTextBrowser>
#include <QtTest>

#include "HelpBrowser.hpp"
#include "MainWindow.hpp"
#include "main_window_test_support.hpp"
#include "plots/TimeSeriesPlot.hpp"
#include "ui_test_support.hpp"

using namespace chainlab::ui;

namespace {

QAction* actionWithShortcut(QWidget& window, const QKeySequence& key) {
    for (QAction* a : window.findChildren<QAction*>())
        if (a->shortcut() == key) return a;
    return nullptr;
}

QString resourceText(const QString& document) {
    QFile file(QStringLiteral(":/docs/") + document);
    if (!file.open(QIODevice::ReadOnly)) return QString();
    return QString::fromUtf8(file.readAll());
}

}  // namespace

class HelpBrowserTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { testing::isolate(); }

    void f1OpensTheManualWithItsTitle() {
        MainWindow w(testing::quietWindowOptions());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.findChild<HelpBrowser*>() == nullptr);
        QAction* f1 = actionWithShortcut(w, QKeySequence(Qt::Key_F1));
        QVERIFY2(f1 != nullptr, "no action on F1");
        f1->trigger();
        auto* help = w.findChild<HelpBrowser*>();
        QVERIFY(help != nullptr);
        QVERIFY(help->isVisible());
        QVERIFY(help->isWindow());
        QCOMPARE(help->documentTitle(), QStringLiteral("ChainLab manual"));
        QCOMPARE(help->windowTitle(), QStringLiteral("ChainLab manual"));
        const QString text = help->browser()->toPlainText();
        for (const char* heading : {"1 Getting started", "3.3 The slow flow", "4.1 Integrators",
                                    "6.6 sweep", "10 Limitations"})
            QVERIFY2(text.contains(QLatin1String(heading)), heading);
        // A second F1 raises the same window.
        f1->trigger();
        QCOMPARE(w.findChildren<HelpBrowser*>().size(), qsizetype(1));

        QAction* guide = nullptr;
        for (QAction* a : w.menuBar()->findChildren<QAction*>())
            if (a->text().remove(u'&') == QLatin1String("Teaching guide")) guide = a;
        QVERIFY(guide != nullptr);
        guide->trigger();
        QCOMPARE(help->documentTitle(), QStringLiteral("ChainLab teaching guide"));
    }

    void everyDockHasItsSection() {
        MainWindow w(testing::quietWindowOptions());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCOMPARE(HelpBrowser::sectionFor(w.timeSeriesPlot()), QStringLiteral("5.4"));
        HelpBrowser* help = HelpBrowser::open(&w, HelpBrowser::sectionFor(w.timeSeriesPlot()));
        QCOMPARE(help->currentHeading(), QStringLiteral("5.4 Time series"));
        QVERIFY(help->browser()->verticalScrollBar()->value() > 0);
        const QList<QDockWidget*> docks = w.findChildren<QDockWidget*>();
        QVERIFY(docks.size() >= 9);
        for (QDockWidget* dock : docks) {
            const QString section = HelpBrowser::sectionFor(dock->widget());
            QVERIFY2(!section.isEmpty(), qPrintable(dock->objectName()));
            QVERIFY2(help->showSection(section), qPrintable(section));
            // The section is the one about this view: its heading names the dock.
            QVERIFY2(
                help->currentHeading().contains(dock->windowTitle(), Qt::CaseInsensitive),
                qPrintable(dock->windowTitle() + QStringLiteral(" → ") + help->currentHeading()));
        }
        QVERIFY(HelpBrowser::sectionFor(nullptr).isEmpty());
        QVERIFY(!help->showSection(QStringLiteral("99.9")));
    }

    void everyCitedSectionExists() {
        MainWindow w(testing::quietWindowOptions());
        HelpBrowser* help = HelpBrowser::open(&w);
        const QRegularExpression citation(QStringLiteral("Manual §(\\d+(?:\\.\\d+)*)"));
        QStringList cited;
        for (QWidget* widget : w.findChildren<QWidget*>()) {
            for (auto m = citation.globalMatch(widget->toolTip()); m.hasNext();)
                cited << m.next().captured(1);
        }
        for (QAction* action : w.findChildren<QAction*>()) {
            for (auto m = citation.globalMatch(action->toolTip()); m.hasNext();)
                cited << m.next().captured(1);
        }
        QVERIFY2(cited.size() >= 5, qPrintable(cited.join(u' ')));
        for (const QString& section : cited) {
            QVERIFY2(help->showSection(section), qPrintable(section));
            QVERIFY(help->currentHeading().startsWith(section + u' '));
        }
    }

    void headingAnchorsAreGitHubs() {
        QCOMPARE(HelpBrowser::headingAnchor(QStringLiteral("5.10 Sweep / Map")),
                 QStringLiteral("510-sweep--map"));
        QCOMPARE(
            HelpBrowser::headingAnchor(QStringLiteral("3.5 Cross-correlation, Δτ_max and r_max")),
            QStringLiteral("35-cross-correlation-δτ_max-and-r_max"));
    }

    void everyLinkOfTheDocumentsLeadsToAHeading() {
        HelpBrowser help;
        help.show();
        const QRegularExpression link(QStringLiteral("\\]\\(([^)\\s]+)\\)"));
        int followed = 0;
        for (const QString& document :
             {QStringLiteral("manual.md"), QStringLiteral("teaching.md")}) {
            const QString text = resourceText(document);
            QVERIFY2(!text.isEmpty(), qPrintable(document));
            for (auto m = link.globalMatch(text); m.hasNext();) {
                const QUrl url(m.next().captured(1));
                if (!url.scheme().isEmpty()) continue;  // external
                QVERIFY(help.showDocument(document));
                help.followLink(url);
                if (url.hasFragment()) {
                    QVERIFY2(
                        HelpBrowser::headingAnchor(help.currentHeading()) == url.fragment(),
                        qPrintable(url.toString() + QStringLiteral(" → ") + help.currentHeading()));
                } else {
                    QVERIFY2(!help.documentTitle().isEmpty(), qPrintable(url.toString()));
                    QVERIFY(help.browser()->source().path().endsWith(url.path()));
                }
                ++followed;
            }
        }
        QVERIFY(followed > 60);  // the manual's contents, the documents' links to each other
    }
};

QTEST_MAIN(HelpBrowserTest)
#include "helpbrowser_test.moc"
