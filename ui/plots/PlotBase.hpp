// The live plots' base, on the figure base (presentation mode, atomic export): wheel zoom and
// drag pan, a double-click (or "reset view") that returns to automatic ranges, the house fonts,
// and the refresh from the TraceStore's context in the frame scheduler's two steps (refresh,
// then the replot it asked for).
#pragma once

#include <QColor>
#include <QString>
#include <limits>
#include <vector>

#include "DotThinning.hpp"
#include "Figure.hpp"
#include "LiveGraph.hpp"
#include "PlotContext.hpp"

namespace chainlab::ui {

class PlotBase : public Figure {
    Q_OBJECT
  public:
    explicit PlotBase(const QString& title, QWidget* parent = nullptr);

    const QString& title() const { return figureName(); }
    // Redraws from the context: the plot's own updateFrom() with what changed, then, when that
    // changed what is drawn, the replot it needs. Cheap when nothing changed.
    void refresh(const PlotContext& context);
    // Forgets the run (new scenario): clears curves.
    virtual void clearRun() {}
    // True once the plot shows data of the current run (for tests and the screenshot).
    virtual bool hasData() const = 0;

    void resetView();
    bool userView() const { return userView_; }
    // While a run streams in, curves are drawn without antialiasing and, outside presentation
    // mode, one pixel wide: the raster engine draws such lines on its fast path, where wider or
    // antialiased ones are stroked as polygons at two to four times the cost. A stopped run, and
    // every export, is drawn smooth at the curves' own widths.
    // A live frame may also reduce its curves to the pixel columns they paint; the first refresh
    // after the run stops draws them from every sample again.
    void setLive(bool live);
    bool live() const { return live_; }
    // The main window draws a live frame in steps (each plot's refresh, then its replot, as
    // separate events) so that no single event holds the GUI thread for long: a staged plot's
    // refresh only marks the replot it needs, and the window replots it in the next step.
    void setStagedReplot(bool staged) { staged_ = staged; }
    bool replotPending() const { return replotPending_; }

  signals:
    void viewReset();

  protected:
    // Styles an axis rect's axes with the house font and the quantity labels.
    void styleAxes(QCPAxisRect* rect, const QString& xLabel, const QString& yLabel);
    QPen curvePen(const QColor& colour, double width = 1.4,
                  Qt::PenStyle style = Qt::SolidLine) const;
    // Rescales every axis whose view the user has not taken over.
    void autoRange();
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void addMarkers(QCPAxisRect* rect, const std::vector<LiveMarker>& markers, bool labels);
    // Subclasses call it once their axis rects exist.
    void applyFonts() { applyHouseFonts(); }
    void applyPresentation(bool) override {
        applyHouseFonts();
        applyCurveLook();
        forgetDrawn(true);  // the curves' pens are the mode's (curvePen): rebuilt at the refresh
    }
    void beginExport() override;
    void endExport() override;
    // A queued replot, or a pending one if staged: the end of a redraw outside refresh() (a
    // control edited), which refresh() does itself.
    void requestReplot();

    // What changed in the store and the chosen oscillators since the last refresh (Chosen: the
    // curves are to be rebuilt).
    enum class TraceChange { None, Data, Chosen };
    // What refresh() hands the plot's own part.
    struct Refresh {
        const PlotContext& context;
        std::vector<std::size_t> chosen;  // at most limitChosen()'s number of them
        TraceChange change;
    };
    // The plot's own part of a refresh: takes what changed into its plottables; true when
    // that changed what is drawn (refresh() then asks for the replot).
    virtual bool updateFrom(const Refresh& refresh) = 0;
    // At most maxShown of the chosen oscillators reach updateFrom() (default: all).
    void limitChosen(std::size_t maxShown) { maxShown_ = maxShown; }
    // A plot drawn from the trace alone: its updateFrom() is skipped while the store and the
    // chosen oscillators are as last drawn.
    void skipUnchangedTrace() { skipUnchangedTrace_ = true; }
    // The next refresh reports Data (or Chosen when chosenToo) whatever the store holds.
    void forgetDrawn(bool chosenToo);

  private:
    // Compares the store's revision and the chosen oscillators with those last drawn, and
    // remembers the new ones.
    TraceChange traceChange(const TraceStore& store, const std::vector<std::size_t>& chosen);
    // The pens and antialiasing of the look in force (live or finished); curves keep their own
    // width in a property, so a plottable made while live gets it back when the run stops.
    void applyCurveLook();
    bool streamingLook() const { return live_ && !exporting_; }

    bool userView_ = false;
    bool exporting_ = false;
    std::vector<QCPAbstractItem*> markerItems_;
    quint64 drawnRevision_ = ~0ull;
    std::vector<std::size_t> drawnChosen_;
    bool chosenDrawn_ = false;
    std::size_t maxShown_ = std::numeric_limits<std::size_t>::max();
    bool skipUnchangedTrace_ = false;
    bool staged_ = false;
    bool replotPending_ = false;
    bool live_ = false;
};

// "X_3" and the like in the paper's notation with a real subscript digit where one exists.
QString oscillatorLabel(std::size_t i);

}  // namespace chainlab::ui
