// The chain view's header at 1280 × 720 and 1920 × 1080, live and in replay, normal and in
// presentation mode: every control is shown, none overlaps another, all lie inside the window
// and the chain still has room; the captions drawn over the chain (measured in the overlay's
// font) stay clear of the phase legend. CHAINLAB_HEADER_SHOTS=DIR writes a screenshot of each
// case there, to look at.
#include <QDockWidget>
#include <QFontMetricsF>
#include <QtTest>

#include "MainWindow.hpp"
#include "chainview/ChainView.hpp"
#include "main_window_test_support.hpp"
#include "ui_test_support.hpp"

using namespace chainlab;
using namespace chainlab::ui;

namespace {

QRect inWindow(const QWidget* widget, const QWidget* window) {
    return QRect(widget->mapTo(window, QPoint(0, 0)), widget->size());
}

// The controls of the header: the visible widgets of its visible groups.
QList<QWidget*> headerControls(QWidget* header) {
    QList<QWidget*> controls;
    for (QWidget* group : header->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly)) {
        if (!group->isVisible()) continue;
        for (QWidget* c : group->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly))
            if (c->isVisible()) controls << c;
    }
    return controls;
}

double textWidth(const TextLabel& label) {
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPixelSize(std::max(1, static_cast<int>(label.pixelSize + 0.5)));
    font.setBold(label.bold);
    return QFontMetricsF(font).horizontalAdvance(label.text);
}

}  // namespace

class ChainViewHeaderTest : public QObject {
    Q_OBJECT
  private:
    static void checkHeader(MainWindow& w, const QString& what, bool replay) {
        QWidget* header = w.chainView()->findChild<QWidget*>(QStringLiteral("chainViewToolbar"));
        QVERIFY(header);
        QStringList expected = {"frictionToggle", "frictionMu",   "frictionEta", "scaleMode",
                                "scaleFactor",    "playbackMode", "chainExport"};
        if (replay)
            expected << "replayPlay"
                     << "replaySpeed"
                     << "replayScrubber"
                     << "replayTau";
        const QList<QWidget*> controls = headerControls(header);
        QStringList shown;
        for (const QWidget* c : controls) shown << c->objectName();
        for (const QString& name : expected)
            QVERIFY2(shown.contains(name), qPrintable(what + ": " + name + " not shown"));
        const QRect window = w.rect();
        const QRect view = inWindow(w.chainView(), &w);
        const QRect bar = inWindow(header, &w);
        for (int a = 0; a < controls.size(); ++a) {
            const QRect r = inWindow(controls[a], &w);
            const QString name = what + ": " + controls[a]->objectName();
            QVERIFY2(window.contains(r), qPrintable(name + " outside the window"));
            QVERIFY2(view.contains(r) && bar.contains(r),
                     qPrintable(name + " outside the chain view's header"));
            // Not squeezed below what it needs to show its text.
            QVERIFY2(controls[a]->width() >= controls[a]->minimumSizeHint().width(),
                     qPrintable(name + " squeezed"));
            for (int b = a + 1; b < controls.size(); ++b)
                QVERIFY2(!r.intersects(inWindow(controls[b], &w)),
                         qPrintable(name + " overlaps " + controls[b]->objectName()));
        }
        // The chain keeps a picture under the header, whole inside its dock.
        QWidget* canvas = w.chainView()->canvas();
        QVERIFY2(canvas->height() >= 150, qPrintable(what));
        auto* dock = qobject_cast<QDockWidget*>(w.chainView()->parentWidget());
        QVERIFY(dock);
        QVERIFY2(view.contains(inWindow(canvas, &w)) && inWindow(dock, &w).contains(view),
                 qPrintable(QStringLiteral("%1: the chain is cut off (view %2 px high in a %3 px "
                                           "dock, canvas %4 px)")
                                .arg(what)
                                .arg(view.height())
                                .arg(dock->height())
                                .arg(canvas->height())));

        // The captions over the chain, in the font the overlay draws them with, stay left of
        // the phase legend and its title.
        for (const DisplacementScale scale :
             {DisplacementScale::Auto, DisplacementScale::Fixed, DisplacementScale::True}) {
            for (const bool friction : {false, true}) {
                ChainFrame frame;
                frame.x0 = 0.5;
                frame.X = {0.2, -0.2, 0.2};
                frame.V = {0.0, 0.0, 0.0};
                frame.frictionEnabled = friction;
                frame.tau = 12345.67;
                SceneStyle style;
                style.scale = scale;
                style.textScale = w.chainView()->textScale();
                const ChainGeometry g =
                    buildChainGeometry(frame, std::vector<double>(frame.X.size() + 1, 0.5), style,
                                       QSizeF(w.chainView()->canvas()->size()));
                double legendLeft = g.legendRect.left();
                for (const TextLabel& l : g.labels)
                    if ((l.alignment & Qt::AlignRight) && l.anchor.y() < g.legendRect.bottom())
                        legendLeft = std::min(legendLeft, l.anchor.x() - textWidth(l));
                for (const TextLabel& l : g.labels) {
                    if (!(l.alignment & Qt::AlignLeft) || l.anchor.y() > g.legendRect.bottom() ||
                        l.anchor.x() >= g.legendRect.left())
                        continue;
                    QVERIFY2(l.anchor.x() + textWidth(l) < legendLeft,
                             qPrintable(what + ": \"" + l.text + "\" runs into the legend"));
                    QVERIFY2(l.pixelSize >= 9.0, qPrintable(what + ": " + l.text));
                    // Above the chain: the exciter's label, the exciter and the blocks.
                    const double bottom = l.anchor.y() + 1.3 * l.pixelSize;
                    for (const TextLabel& x : g.labels)
                        if (x.text.startsWith(QStringLiteral("X₀ =")))
                            QVERIFY2(bottom < x.anchor.y() - 1.3 * x.pixelSize,
                                     qPrintable(what + ": \"" + l.text + "\" over the chain"));
                    QVERIFY2(bottom < g.exciterRect.top(), qPrintable(what + ": " + l.text));
                    for (const QRectF& r : g.massRects)
                        QVERIFY2(bottom < r.top(), qPrintable(what + ": " + l.text));
                }
                // The blocks have a height to be seen, on the ground line.
                QCOMPARE(g.massRects.size(), std::size_t(3));
                QVERIFY2(g.massRects[0].height() >= 25.0,
                         qPrintable(QStringLiteral("%1: blocks %2 px high in a %3 px view")
                                        .arg(what)
                                        .arg(g.massRects[0].height())
                                        .arg(w.chainView()->canvas()->height())));
            }
        }
        const QByteArray dir = qgetenv("CHAINLAB_HEADER_SHOTS");
        if (!dir.isEmpty())
            w.grab().save(QString::fromLocal8Bit(dir) + '/' + QString(what).replace(' ', '_') +
                          ".png");
    }

    static void show(MainWindow& w, const QSize& size) {
        w.resize(size);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCOMPARE(w.size(), size);
        QApplication::processEvents();
    }

  private slots:
    void initTestCase() { testing::isolate(); }

    void everyControlFitsAt1280x720And1920x1080() {
        for (const QSize size : {QSize(1280, 720), QSize(1920, 1080)}) {
            MainWindow w(testing::quietWindowOptions());
            show(w, size);
            if (QTest::currentTestFailed()) return;
            const QString what = QStringLiteral("%1x%2").arg(size.width()).arg(size.height());
            checkHeader(w, what + " live", false);
            w.chainView()->setPlayback(ChainView::Playback::Replay);
            QApplication::processEvents();
            QCOMPARE(w.chainView()->playback(), ChainView::Playback::Replay);
            checkHeader(w, what + " replay", true);
        }
    }

    void presentationModeStaysLegibleAt1280x720() {
        const QFont normal = QApplication::font();
        {
            MainWindow w(testing::quietWindowOptions());
            w.setPresentationMode(true, false);  // presenting in a 1280 × 720 window
            show(w, QSize(1280, 720));
            if (QTest::currentTestFailed()) return;
            auto* toggle = w.chainView()->findChild<QWidget*>(QStringLiteral("frictionToggle"));
            QVERIFY(toggle->font().pointSizeF() >= 14.0);  // the projector's large type
            // The drawing's own captions and numbers grow with the window's text.
            QCOMPARE(w.chainView()->textScale(), 14.0 / 9.5);
            checkHeader(w, QStringLiteral("presentation live"), false);
            w.chainView()->setPlayback(ChainView::Playback::Replay);
            QApplication::processEvents();
            checkHeader(w, QStringLiteral("presentation replay"), true);
            w.setPresentationMode(false);
            QCOMPARE(w.chainView()->textScale(), 1.0);
        }
        QApplication::setFont(normal);
    }
};

QTEST_MAIN(ChainViewHeaderTest)
#include "chainview_header_test.moc"
