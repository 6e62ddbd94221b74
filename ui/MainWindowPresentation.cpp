// The main window's presentation mode: the application's type large enough to read from the
// back of a room, every figure's lines thick, full screen, and the docks arranged for a
// projector's few pixels (a 1280 × 720 projector has room for the chain view and one plot in
// large type, not for the normal arrangement's two columns of stacked docks): the parameters,
// the preset notes and the oscillator list share one column of tabs, the parameters scrolling
// in theirs; the chain view and the plots, without their title bars (the plots' tabs name them),
// share the other column's height.
#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QResizeEvent>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QStyle>
#include <QTabBar>
#include <algorithm>

#include "MainWindow.hpp"
#include "ParameterPanel.hpp"
#include "chainview/ChainView.hpp"
#include "plots/Figure.hpp"

namespace chainlab::ui {

namespace {

// The application font's size, normally and in presentation mode; the chain view's own type
// follows the same ratio.
constexpr double kNormalPointSize = 9.5, kPresentationPointSize = 14.0;
// The chain view's share of its column while presenting: the picture under its header of
// controls, the raised plot the rest.
constexpr double kChainShare = 0.42;
const QString kNoTitleBar = QStringLiteral("presentationNoTitleBar");

}  // namespace

void MainWindow::setPresentationMode(bool on, bool fullScreen) {
    if (presentationAction_->isChecked() != on) {
        const QSignalBlocker block(presentationAction_);
        presentationAction_->setChecked(on);
    }
    if (on == presenting_) return;
    presenting_ = on;
    QFont f = QApplication::font();
    f.setPointSizeF(on ? kPresentationPointSize : kNormalPointSize);
    QApplication::setFont(f);
    chainView_->setTextScale(on ? kPresentationPointSize / kNormalPointSize : 1.0);
    // Every figure: the live plots, the docks' diagrams, the sweep and map plots.
    for (Figure* figure : findChildren<Figure*>()) figure->setPresentation(on);
    session_.frames().markAllDirty();  // the live plots' curves in the mode's widths
    // The run's bookkeeping (steps per second, samples and memory) is not for the class, and in
    // the large type it would leave the status bar's messages no room.
    rateLabel_->setVisible(!on);
    memoryLabel_->setVisible(!on);
    if (on) {
        normalState_ = saveState();
        arrangeForPresentation();
        if (fullScreen) showFullScreen();
    } else {
        leavePresentationArrangement();
        if (isFullScreen()) showNormal();
    }
}

void MainWindow::arrangeForPresentation() {
    tabifyDockWidget(parametersDock_, notesDock_);
    tabifyDockWidget(parametersDock_, oscillatorsDock_);
    parametersDock_->raise();
    // An empty widget instead of the title bar: the docks keep their place, the pixels go to
    // the picture.
    for (QDockWidget* dock : presentedDocks()) {
        auto* none = new QWidget(dock);
        none->setObjectName(kNoTitleBar);
        dock->setTitleBarWidget(none);
    }
    // Whole names on the docks' tabs (the large type would elide them to "M…"); tabs that do
    // not fit scroll.
    for (QTabBar* tabs : findChildren<QTabBar*>(QString(), Qt::FindDirectChildrenOnly)) {
        tabs->setElideMode(Qt::ElideNone);
        tabs->setUsesScrollButtons(true);
    }
    fitDocksForPresentation();
}

QList<QDockWidget*> MainWindow::presentedDocks() const {
    // The chain view, and the plots with every dock tabbed with them (the Lyapunov tab): the
    // plots' tabs name them.
    QList<QDockWidget*> docks = tabifiedDockWidgets(plotDocks_.front());
    docks << plotDocks_.front() << chainDock_;
    return docks;
}

void MainWindow::fitDocksForPresentation() {
    // The parameters whole in their column where that takes at most a third of the window;
    // in a narrower column their rows put fields under labels (down to the panel's minimum
    // width), so they still scroll up and down only.
    auto* scroll = qobject_cast<QScrollArea*>(parametersDock_->widget());
    const int panel = std::max(panel_->sizeHint().width(), panel_->minimumSizeHint().width()) +
                      2 * scroll->frameWidth() + scroll->verticalScrollBar()->sizeHint().width();
    const int left = std::min(panel, width() / 3);
    resizeDocks({parametersDock_, chainDock_}, {left, width() - left}, Qt::Horizontal);
    QDockWidget* plot = plotDocks_.front();
    const int column = chainDock_->height() + plot->height();
    if (column <= 0) return;
    const int chain = static_cast<int>(column * kChainShare);
    resizeDocks({chainDock_, plot}, {chain, column - chain}, Qt::Vertical);
}

void MainWindow::leavePresentationArrangement() {
    // Every dock given no title bar, wherever it was moved since.
    for (QDockWidget* dock : findChildren<QDockWidget*>()) {
        QWidget* bar = dock->titleBarWidget();
        if (bar == nullptr || bar->objectName() != kNoTitleBar) continue;
        dock->setTitleBarWidget(nullptr);
        delete bar;
    }
    for (QTabBar* tabs : findChildren<QTabBar*>(QString(), Qt::FindDirectChildrenOnly))
        tabs->setElideMode(static_cast<Qt::TextElideMode>(
            tabs->style()->styleHint(QStyle::SH_TabBar_ElideMode, nullptr, tabs)));
    restoreState(normalState_);
}

void MainWindow::resizeEvent(QResizeEvent* event) {
    QMainWindow::resizeEvent(event);
    if (presenting_) fitDocksForPresentation();
}

}  // namespace chainlab::ui
