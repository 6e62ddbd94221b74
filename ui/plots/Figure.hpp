// The one base of every ChainLab figure (the live plots, the sweep and map plots, the dock
// diagrams): a QCustomPlot with a name, the presentation mode (View → Presentation: larger
// fonts and lines for projectors) and export to PNG, PDF or SVG by the file's extension,
// written atomically (the file appears whole or not at all).
//
// Presentation: a figure that keeps the house fonts (the live plots, the Lyapunov plot) sets
// them absolutely in applyPresentation(); any other figure has its fonts and axis lines scaled
// by kPresentationScale and back, so it keeps its own proportions.
#pragma once

#include <qcustomplot.h>
#include <QString>

#include "FigureFile.hpp"

namespace chainlab::ui {

class Figure : public QCustomPlot {
    Q_OBJECT
  public:
    explicit Figure(QWidget* parent = nullptr) : Figure(QString(), parent) {}
    explicit Figure(const QString& name, QWidget* parent = nullptr);

    // The figure's name (a live plot's tab title; a default file name).
    const QString& figureName() const { return name_; }
    void setFigureName(const QString& name) { name_ = name; }

    void setPresentation(bool on);
    bool presentation() const { return presentation_; }
    // Line widths scale with the mode.
    double lineScale() const { return presentation_ ? 2.0 : 1.0; }

    // Writes PNG, PDF or SVG (by the file's extension) atomically: width × height pixels at
    // 96 dpi, or of the size and dpi chosen in the figure export dialog (FigureFile.hpp).
    bool exportTo(const QString& path, QString* error, int width = 1200, int height = 800);
    bool exportTo(const QString& path, const FigureSize& size, QString* error);

    static constexpr double kPresentationScale = 15.0 / 9.5;

  protected:
    // Around an export: a figure drawn in a cheaper look while it streams (PlotBase) switches to
    // its finished look for the file, and back.
    virtual void beginExport() {}
    virtual void endExport() {}
    // The mode's look; by default fonts and axis lines scaled (see the header comment).
    virtual void applyPresentation(bool on);
    // The house fonts of the live plots for the current mode, on every axis and the legend:
    // 9.5 pt ticks and 10.5 pt labels, 15 and 17 pt presenting.
    void applyHouseFonts();

  private:
    QString name_;
    bool presentation_ = false;
};

}  // namespace chainlab::ui
