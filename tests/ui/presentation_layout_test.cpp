// The main window in presentation mode on a classroom's 1280 × 720 projector and a 1920 × 1080
// screen: every control on screen is inside the window, clipped by nothing, overlapped by no
// other control and not squeezed below its size hint, or it lies in a scroll area that can
// scroll to it; the toolbar and the menu bar show all their entries; the chain view and the
// raised plot get a good share of the height; the docks' tabs show whole names; the text is
// large and the plots' lines thick.
// Leaving the mode gives the window its arrangement back. CHAINLAB_LAYOUT_SHOTS=DIR writes a
// screenshot of each case there, to look at. The parameters scroll up and down only, in each of
// the chain's forms: every control within the width of their view, nothing to scroll sideways.
#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QScrollArea>
#include <QScrollBar>
#include <QSlider>
#include <QStatusBar>
#include <QTabBar>
#include <QToolBar>
#include <QtTest>
#include <algorithm>

#include "MainWindow.hpp"
#include "ParameterPanel.hpp"
#include "chainview/ChainView.hpp"
#include "main_window_test_support.hpp"
#include "plots/PlotBase.hpp"
#include "ui_test_support.hpp"

using namespace chainlab;
using namespace chainlab::ui;

namespace {

// The point size the window's text has at least while presenting.
constexpr double kPresentationPointSize = 14.0;

QString nameOf(const QWidget* w) {
    QString name = w->objectName();
    if (name.isEmpty()) {
        if (const auto* b = qobject_cast<const QAbstractButton*>(w)) name = b->text();
        if (const auto* l = qobject_cast<const QLabel*>(w)) name = l->text().left(30);
    }
    return QStringLiteral("%1 \"%2\"").arg(QLatin1String(w->metaObject()->className()), name);
}

bool isControl(const QWidget* w) {
    return qobject_cast<const QAbstractButton*>(w) || qobject_cast<const QLineEdit*>(w) ||
           qobject_cast<const QAbstractSpinBox*>(w) || qobject_cast<const QComboBox*>(w) ||
           qobject_cast<const QSlider*>(w);
}

// A control's own parts (a spin box's line edit, a tab bar's scroll buttons) are the control.
bool isPartOfAControl(const QWidget* w, const QWidget* window) {
    for (const QWidget* p = w->parentWidget(); p && p != window; p = p->parentWidget())
        if (isControl(p) || qobject_cast<const QTabBar*>(p)) return true;
    return false;
}

// On screen: shown, and not in a dock tab behind another one.
bool onScreen(const QWidget* w, const QWidget* window) {
    if (!w->isVisible()) return false;
    for (const QWidget* p = w; p && p != window; p = p->parentWidget())
        if (qobject_cast<const QDockWidget*>(p) && p->visibleRegion().isEmpty()) return false;
    return true;
}

QScrollArea* scrollAreaOf(const QWidget* w, const QWidget* window) {
    for (QWidget* p = w->parentWidget(); p && p != window; p = p->parentWidget())
        if (auto* area = qobject_cast<QScrollArea*>(p)) return area;
    return nullptr;
}

// Where nothing cuts w off: every ancestor up to `top` contains it whole.
QString clipping(const QWidget* w, const QWidget* top) {
    for (const QWidget* p = w->parentWidget(); p; p = p->parentWidget()) {
        const QRect r(w->mapTo(p, QPoint(0, 0)), w->size());
        if (!p->rect().contains(r))
            return QStringLiteral("cut off by %1 (%2,%3 %4×%5 in %6×%7)")
                .arg(nameOf(p))
                .arg(r.x())
                .arg(r.y())
                .arg(r.width())
                .arg(r.height())
                .arg(p->width())
                .arg(p->height());
        if (p == top) break;
    }
    return QString();
}

}  // namespace

class PresentationLayoutTest : public QObject {
    Q_OBJECT
  private:
    // Every on-screen control of the window checked; the failures, one a line.
    static QStringList layoutProblems(MainWindow& w) {
        QStringList problems;
        struct Item {
            QWidget* widget;
            QScrollArea* scroll;
            QRect rect;  // in the window, or in the scroll area's content
        };
        QList<Item> items;
        for (QWidget* c : w.findChildren<QWidget*>()) {
            const bool control = isControl(c);
            const auto* label = qobject_cast<const QLabel*>(c);
            if (!control && !(label && !label->text().isEmpty())) continue;
            if (!onScreen(c, &w) || isPartOfAControl(c, &w) || c->window() != &w) continue;
            // A dock's own title buttons (float, close) are drawn over its title bar.
            if (c->objectName().startsWith(QLatin1String("qt_"))) continue;
            const QString name = nameOf(c);
            QScrollArea* scroll = scrollAreaOf(c, &w);
            const QString cut = clipping(c, scroll ? scroll->widget() : &w);
            if (!cut.isEmpty()) problems << name + ": " + cut;
            QRect rect(
                c->mapTo(scroll ? scroll->widget() : static_cast<QWidget*>(&w), QPoint(0, 0)),
                c->size());
            if (scroll) {
                if (scroll->horizontalScrollBarPolicy() == Qt::ScrollBarAlwaysOff &&
                    rect.right() >= scroll->viewport()->width())
                    problems << name +
                                    ": past the right edge of a scroll area that cannot "
                                    "scroll sideways";
            } else if (!w.rect().contains(rect)) {
                problems << name + ": outside the window";
            }
            if (control) {
                if (c->height() < c->sizeHint().height())
                    problems << QStringLiteral("%1: %2 px high, needs %3")
                                    .arg(name)
                                    .arg(c->height())
                                    .arg(c->sizeHint().height());
                if (c->width() < c->minimumSizeHint().width())
                    problems << QStringLiteral("%1: %2 px wide, needs %3")
                                    .arg(name)
                                    .arg(c->width())
                                    .arg(c->minimumSizeHint().width());
            }
            const double points = QFontInfo(c->font()).pointSizeF();
            if (points < kPresentationPointSize - 0.01)
                problems << QStringLiteral("%1: %2 pt text").arg(name).arg(points);
            items.append({c, scroll, rect});
        }
        for (int a = 0; a < items.size(); ++a)
            for (int b = a + 1; b < items.size(); ++b)
                if (items[a].scroll == items[b].scroll && items[a].rect.intersects(items[b].rect) &&
                    !items[a].widget->isAncestorOf(items[b].widget) &&
                    !items[b].widget->isAncestorOf(items[a].widget))
                    problems << nameOf(items[a].widget) + " overlaps " + nameOf(items[b].widget);
        // The scroll areas themselves leave room to scroll through.
        for (QScrollArea* area : w.findChildren<QScrollArea*>()) {
            if (!onScreen(area, &w) || !area->widget()) continue;
            const QString cut = clipping(area, &w);
            if (!cut.isEmpty()) problems << nameOf(area) + ": " + cut;
            if (area->viewport()->height() < 120)
                problems << QStringLiteral("%1: a %2 px high view to scroll in")
                                .arg(nameOf(area))
                                .arg(area->viewport()->height());
        }
        // The status bar's messages ("Run finished at τ = …") keep room left of its labels.
        int firstLabel = w.statusBar()->width();
        for (QWidget* label :
             w.statusBar()->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly))
            if (label->isVisible()) firstLabel = std::min(firstLabel, label->x());
        if (firstLabel < 0.3 * w.statusBar()->width())
            problems << QStringLiteral("the status bar's messages have %1 of its %2 px")
                            .arg(firstLabel)
                            .arg(w.statusBar()->width());
        // The docks' tabs show their whole names.
        for (QTabBar* tabs : w.findChildren<QTabBar*>()) {
            if (!onScreen(tabs, &w)) continue;
            for (int i = 0; i < tabs->count(); ++i)
                if (tabs->tabRect(i).width() <
                    tabs->fontMetrics().horizontalAdvance(tabs->tabText(i)))
                    problems << QStringLiteral("tab \"%1\": its name cut short (%2 px)")
                                    .arg(tabs->tabText(i))
                                    .arg(tabs->tabRect(i).width());
        }
        // No entry hidden behind a toolbar's or the menu bar's extension button.
        for (QToolBar* bar : w.findChildren<QToolBar*>()) {
            if (!bar->isVisible()) continue;
            for (QAction* action : bar->actions()) {
                QWidget* shown = bar->widgetForAction(action);
                if (!action->isSeparator() && action->isVisible() && shown && !shown->isVisible())
                    problems << QStringLiteral("toolbar %1: \"%2\" behind the extension button")
                                    .arg(bar->objectName(), action->text());
            }
        }
        for (QAction* action : w.menuBar()->actions()) {
            const QRect r = w.menuBar()->actionGeometry(action);
            if (action->isVisible() && (r.isEmpty() || !w.menuBar()->rect().contains(r)))
                problems << QStringLiteral("menu \"%1\" not in the menu bar").arg(action->text());
        }
        return problems;
    }

    // The parameters scroll up and down only: no sideways scroll bar (none shown, nothing to
    // scroll to) and every control of the panel within the width of the view it scrolls in.
    static QStringList panelWidthProblems(MainWindow& w) {
        QStringList problems;
        auto* dock = w.findChild<QDockWidget*>(QStringLiteral("ParametersDock"));
        auto* scroll = dock ? qobject_cast<QScrollArea*>(dock->widget()) : nullptr;
        auto* panel = scroll ? qobject_cast<ParameterPanel*>(scroll->widget()) : nullptr;
        if (!panel) return {QStringLiteral("no parameter panel in a scroll area")};
        const QScrollBar* sideways = scroll->horizontalScrollBar();
        if (sideways->isVisible() || sideways->maximum() > 0)
            problems << QStringLiteral(
                            "the parameters scroll sideways (%1 px; panel %2 px, needs "
                            "%3, in a %4 px view)")
                            .arg(sideways->maximum())
                            .arg(panel->width())
                            .arg(panel->minimumSizeHint().width())
                            .arg(scroll->viewport()->width());
        const int viewWidth = scroll->viewport()->width();
        for (QWidget* c : panel->findChildren<QWidget*>()) {
            if (!isControl(c) || !c->isVisibleTo(panel) || isPartOfAControl(c, panel)) continue;
            const QRect r(c->mapTo(scroll->viewport(), QPoint(0, 0)), c->size());
            if (r.left() < 0 || r.right() >= viewWidth)
                problems << QStringLiteral("%1: x %2 to %3 outside the %4 px wide view")
                                .arg(nameOf(c))
                                .arg(r.left())
                                .arg(r.right())
                                .arg(viewWidth);
            if (c->width() < c->minimumSizeHint().width())
                problems << QStringLiteral("%1: %2 px wide, needs %3")
                                .arg(nameOf(c))
                                .arg(c->width())
                                .arg(c->minimumSizeHint().width());
        }
        return problems;
    }

    // Where each dock is: its area, shown or not, its tab group, its own title bar or not.
    static QStringList arrangement(MainWindow& w) {
        QStringList docks;
        for (QDockWidget* dock : w.findChildren<QDockWidget*>()) {
            QStringList group;
            for (QDockWidget* other : w.tabifiedDockWidgets(dock)) group << other->objectName();
            group.sort();
            docks << QStringLiteral("%1 area %2 %3 tabbed with [%4]%5")
                         .arg(dock->objectName())
                         .arg(static_cast<int>(w.dockWidgetArea(dock)))
                         .arg(dock->isHidden() ? QStringLiteral("hidden") : QStringLiteral("shown"))
                         .arg(group.join(','))
                         .arg(dock->titleBarWidget() ? QStringLiteral(", no title bar")
                                                     : QString());
        }
        docks.sort();
        return docks;
    }

    static void checkSpace(MainWindow& w, const QString& what) {
        // The chain view: a good share of the height, its picture whole inside its dock.
        auto* dock = qobject_cast<QDockWidget*>(w.chainView()->parentWidget());
        QVERIFY(dock);
        const QRect view(w.chainView()->mapTo(&w, QPoint(0, 0)), w.chainView()->size());
        const QRect canvas(w.chainView()->canvas()->mapTo(&w, QPoint(0, 0)),
                           w.chainView()->canvas()->size());
        const QRect dockRect(dock->mapTo(&w, QPoint(0, 0)), dock->size());
        QVERIFY2(dockRect.contains(view) && view.contains(canvas),
                 qPrintable(QStringLiteral("%1: the chain is cut off (view %2 px high in a %3 px "
                                           "dock)")
                                .arg(what)
                                .arg(view.height())
                                .arg(dock->height())));
        QVERIFY2(dock->height() >= 0.3 * w.height(),
                 qPrintable(QStringLiteral("%1: the chain view's dock is %2 px of %3")
                                .arg(what)
                                .arg(dock->height())
                                .arg(w.height())));
        QVERIFY2(w.chainView()->canvas()->height() >= 150, qPrintable(what));
        // The raised plot: as much again, large type and thick lines.
        PlotBase* shown = nullptr;
        for (PlotBase* p : w.plots())
            if (onScreen(p, &w)) shown = p;
        QVERIFY2(shown, qPrintable(what + ": no plot on screen"));
        QVERIFY2(shown->height() >= 0.3 * w.height(),
                 qPrintable(QStringLiteral("%1: the plot is %2 px of %3")
                                .arg(what)
                                .arg(shown->height())
                                .arg(w.height())));
        QVERIFY(shown->presentation());
        QVERIFY(shown->xAxis->tickLabelFont().pointSizeF() >= 15.0);
        QVERIFY(shown->xAxis->basePen().widthF() >= 2.0);
        for (int g = 0; g < shown->graphCount(); ++g)
            QVERIFY2(shown->graph(g)->pen().widthF() >= 2.0,
                     qPrintable(what + ": a thin curve in " + shown->title()));
    }

    static void show(MainWindow& w, const QSize& size) {
        // The offscreen platform answers a change of window state late: let it settle first.
        QApplication::processEvents();
        w.showNormal();
        QApplication::processEvents();
        w.resize(size);
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QApplication::processEvents();
        QCOMPARE(w.size(), size);
    }

  private slots:
    void initTestCase() { testing::isolate(); }

    void presentationModeFitsAt1280x720And1920x1080_data() {
        QTest::addColumn<QSize>("size");
        QTest::newRow("1280x720") << QSize(1280, 720);
        QTest::newRow("1920x1080") << QSize(1920, 1080);
    }
    void presentationModeFitsAt1280x720And1920x1080() {
        QFETCH(QSize, size);
        const QFont normal = QApplication::font();
        {
            MainWindow w(testing::quietWindowOptions());
            w.resize(size);
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            const QStringList normalArrangement = arrangement(w);
            w.setPresentationMode(true);
            show(w, size);
            if (QTest::currentTestFailed()) return;
            const QString what = QStringLiteral("%1x%2").arg(size.width()).arg(size.height());
            // A short run, so that the plots have curves.
            w.controller().step();
            QTRY_VERIFY_WITH_TIMEOUT(!w.controller().isRunning(), 20000);
            w.refreshAll();
            QApplication::processEvents();
            const QByteArray dir = qgetenv("CHAINLAB_LAYOUT_SHOTS");
            if (!dir.isEmpty())
                w.grab().save(QString::fromLocal8Bit(dir) + "/presentation-" + what + ".png");
            const QStringList problems = layoutProblems(w);
            QVERIFY2(problems.isEmpty(), qPrintable(what + ":\n" + problems.join('\n')));
            checkSpace(w, what);
            if (QTest::currentTestFailed()) return;
            // The parameters in each of the chain's three forms (their own fields each).
            auto* form = w.findChild<QComboBox*>(QStringLiteral("chainForm"));
            QVERIFY(form);
            for (int kind = 0; kind < form->count(); ++kind) {
                form->setCurrentIndex(kind);
                QApplication::processEvents();
                const QStringList sideways = panelWidthProblems(w);
                QVERIFY2(sideways.isEmpty(),
                         qPrintable(QStringLiteral("%1, chain form %2:\n%3")
                                        .arg(what, form->currentText(), sideways.join('\n'))));
            }
            form->setCurrentIndex(0);
            // Back to the normal mode: the docks as they were.
            w.setPresentationMode(false);
            show(w, size);
            QCOMPARE(arrangement(w), normalArrangement);
        }
        QApplication::setFont(normal);
    }
};

QTEST_MAIN(PresentationLayoutTest)
#include "presentation_layout_test.moc"
