#include "SweepFigures.hpp"

#include <QApplication>
#include <QFile>
#include <cmath>
#include <cstdlib>

#include "MapPlot.hpp"
#include "Palette.hpp"
#include "SweepPlot.hpp"

namespace chainlab::ui {

const char* sweepQuantityName(SweepQuantity q) {
    switch (q) {
        case SweepQuantity::DtauMax:
            return "dtau_max";
        case SweepQuantity::RMax:
            return "r_max";
        case SweepQuantity::Amplitude:
            return "amplitude";
        case SweepQuantity::Range:
            return "range";
        case SweepQuantity::DtauMaxNeighbour:
            return "dtau_max_neighbour";
        case SweepQuantity::RMaxNeighbour:
            return "r_max_neighbour";
    }
    return "?";
}

std::string sweepQuantityLabel(SweepQuantity q) {
    switch (q) {
        case SweepQuantity::DtauMax:
            return "Δτ_max/T (X_i vs X_0)";
        case SweepQuantity::RMax:
            return "r_max (X_i vs X_0)";
        case SweepQuantity::Amplitude:
            return "amplitude (half peak-to-peak)";
        case SweepQuantity::Range:
            return "ΔX_i = X_i^max − X_i^min";
        case SweepQuantity::DtauMaxNeighbour:
            return "Δτ_max/T (X_i vs X_i−1)";
        case SweepQuantity::RMaxNeighbour:
            return "r_max (X_i vs X_i−1)";
    }
    return "";
}

bool sweepQuantityFromName(const std::string& name, SweepQuantity& quantity) {
    for (SweepQuantity q :
         {SweepQuantity::DtauMax, SweepQuantity::RMax, SweepQuantity::Amplitude,
          SweepQuantity::Range, SweepQuantity::DtauMaxNeighbour, SweepQuantity::RMaxNeighbour}) {
        if (name == sweepQuantityName(q)) {
            quantity = q;
            return true;
        }
    }
    return false;
}

double cellQuantity(const SweepCell& cell, std::size_t slot, SweepQuantity q) {
    if (cell.status != CellStatus::Ok || slot >= cell.oscillators.size()) return NAN;
    const CellOscillator& o = cell.oscillators[slot];
    if (o.i == 0) return NAN;
    switch (q) {
        case SweepQuantity::DtauMax:
            return o.dtauMax;
        case SweepQuantity::RMax:
            return o.rMax;
        case SweepQuantity::Amplitude:
            return o.amplitude;
        case SweepQuantity::Range:
            return o.range;
        case SweepQuantity::DtauMaxNeighbour:
            return o.dtauMaxNeighbour;
        case SweepQuantity::RMaxNeighbour:
            return o.rMaxNeighbour;
    }
    return NAN;
}

bool ensureGuiApplication(std::string* error) {
    if (qobject_cast<QApplication*>(QCoreApplication::instance()) != nullptr) return true;
    if (QCoreApplication::instance() != nullptr) {
        if (error) *error = "a non-widget Qt application is already running";
        return false;
    }
    const bool display =
        std::getenv("DISPLAY") != nullptr || std::getenv("WAYLAND_DISPLAY") != nullptr;
    if (!display && std::getenv("QT_QPA_PLATFORM") == nullptr) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    // Lives until the process ends: the CLI draws a few figures and exits.
    static int argc = 1;
    static char name[] = "chainlab-cli";
    static char* argv[] = {name, nullptr};
    new QApplication(argc, argv);
    return true;
}

namespace {

// Saves through a temporary file so that a failed save leaves no half-written PNG.
bool savePlot(QCustomPlot& plot, const FigureOptions& options, const std::string& path,
              std::string* error) {
    const QString target = QString::fromStdString(path);
    const QString temporary = target + QStringLiteral(".part.png");
    if (!plot.savePng(temporary, options.width, options.height)) {
        QFile::remove(temporary);
        if (error) *error = "cannot write " + path;
        return false;
    }
    QFile::remove(target);
    if (!QFile::rename(temporary, target)) {
        QFile::remove(temporary);
        if (error) *error = "cannot rename to " + path;
        return false;
    }
    return true;
}

}  // namespace

bool writeSweepPng(const SweepResult& result, const FigureOptions& options, const std::string& path,
                   std::string* error) {
    if (!ensureGuiApplication(error)) return false;
    SweepPlot plot;
    plot.resize(options.width, options.height);
    plot.setResult(&result);
    plot.setOptions(options);
    plot.rebuild();
    return savePlot(plot, options, path, error);
}

bool writeMapPng(const SweepResult& result, const FigureOptions& options, const std::string& path,
                 std::string* error) {
    if (!result.definition.isMap()) {
        if (error) *error = "not a map (two axes needed)";
        return false;
    }
    if (!ensureGuiApplication(error)) return false;
    MapPlot plot;
    plot.resize(options.width, options.height);
    plot.setResult(&result);
    plot.setOptions(options);
    plot.rebuild();
    return savePlot(plot, options, path, error);
}

bool writeCurvesPng(const std::vector<Curve>& curves, const std::string& xLabel,
                    const std::string& yLabel, const FigureOptions& options,
                    const std::string& path, std::string* error) {
    if (!ensureGuiApplication(error)) return false;
    QCustomPlot plot;
    plot.resize(options.width, options.height);
    plot.plotLayout()->insertRow(0);
    plot.plotLayout()->addElement(0, 0,
                                  new QCPTextElement(&plot, QString::fromStdString(options.title),
                                                     QFont(plot.font().family(), 11, QFont::Bold)));
    const Qt::PenStyle styles[] = {Qt::SolidLine, Qt::DashLine, Qt::DotLine};
    for (const Curve& c : curves) {
        QCPGraph* g = plot.addGraph();
        QPen pen(c.oscillator == 0 ? exciterColour() : oscillatorColour(c.oscillator, c.n));
        pen.setWidthF(1.6);
        pen.setStyle(styles[std::abs(c.style) % 3]);
        g->setPen(pen);
        g->setName(QString::fromStdString(c.label));
        g->setData(QVector<double>(c.x.begin(), c.x.end()), QVector<double>(c.y.begin(), c.y.end()),
                   true);
    }
    plot.xAxis->setLabel(QString::fromStdString(xLabel));
    plot.yAxis->setLabel(QString::fromStdString(yLabel));
    plot.legend->setVisible(true);
    plot.rescaleAxes();
    if (options.yMax > options.yMin) plot.yAxis->setRange(options.yMin, options.yMax);
    plot.replot();
    return savePlot(plot, options, path, error);
}

}  // namespace chainlab::ui
