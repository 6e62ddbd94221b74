#include "LongChainFigures.hpp"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "SpaceTimeLayer.hpp"
#include "SweepPlot.hpp"

namespace chainlab::ui {

namespace {

std::string shortNumber(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.4g", v);
    return buffer;
}

std::string runValues(const Scenario& scenario) {
    std::string text = ", Ω = " + shortNumber(scenario.excitation.Omega) +
                       ", a0 = " + shortNumber(scenario.excitation.a0) +
                       ", n = " + std::to_string(scenario.size());
    if (scenario.friction.enabled)
        text += ", dry friction μ = " + shortNumber(scenario.friction.mu);
    return text;
}

std::string titleLine(const Scenario& scenario) {
    return scenario.title.empty() ? std::string() : "\n" + scenario.title;
}

void addTitle(QCustomPlot& plot, const std::string& title) {
    plot.plotLayout()->insertRow(0);
    plot.plotLayout()->addElement(0, 0,
                                  new QCPTextElement(&plot, QString::fromStdString(title),
                                                     QFont(plot.font().family(), 11, QFont::Bold)));
}

}  // namespace

std::string spaceTimeFigureTitle(const Scenario& scenario, const SpaceTimeAccumulator& grid) {
    std::string text = "Space–time Xᵢ(τ)" + runValues(scenario);
    const std::size_t per = (grid.n() + grid.oscillatorBins() - 1) / grid.oscillatorBins();
    std::string cell;
    if (per > 1) cell = "≤ " + std::to_string(per) + " oscillators";
    if (grid.samplesPerColumn() > 1) {
        cell += (cell.empty() ? "" : " × ") + std::to_string(grid.samplesPerColumn()) + " samples";
    }
    if (!cell.empty()) text += " (cells of " + cell + ": largest |Xᵢ|)";
    return text + titleLine(scenario);
}

std::string transmissionFigureTitle(const Scenario& scenario, const Transmission& t) {
    std::string text = "Transmission along the chain" + runValues(scenario) + ": ";
    text += t.penetrationDepth
                ? "penetration depth ℓ = " + shortNumber(*t.penetrationDepth) + " oscillators"
                : std::string("no decay");
    return text + titleLine(scenario);
}

bool writeSpaceTimePng(const Scenario& scenario, const SpaceTimeAccumulator& grid,
                       const FigureOptions& options, const std::string& path, std::string* error) {
    if (!ensureGuiApplication(error)) return false;
    QCustomPlot plot;
    plot.resize(options.width, options.height);
    QCPAxisRect* rect = plot.axisRect();
    SpaceTimeLayer layer(plot, rect, 0, 0);
    rect->axis(QCPAxis::atBottom)->setLabel(QStringLiteral("τ"));
    rect->axis(QCPAxis::atLeft)->setLabel(QStringLiteral("oscillator i"));
    layer.show(grid.columns(), grid.n());
    layer.map()->rescaleAxes();
    addTitle(plot, options.title.empty() ? spaceTimeFigureTitle(scenario, grid) : options.title);
    return saveFigure(plot, options, path, error);
}

bool writeTransmissionPng(const Scenario& scenario, const Transmission& t,
                          const FigureOptions& options, const std::string& path,
                          std::string* error) {
    if (!ensureGuiApplication(error)) return false;
    QCustomPlot plot;
    plot.resize(options.width, options.height);
    addTitle(plot, options.title.empty() ? transmissionFigureTitle(scenario, t) : options.title);
    QCPGraph* amplitude = plot.addGraph();
    amplitude->setName(QStringLiteral("|Xᵢ| at Ω"));
    amplitude->setPen(QPen(QColor(31, 119, 180), 1.4));
    // A long chain: dots would merge into a line anyway; a short one gets its points marked.
    if (t.amplitude.size() <= 200) {
        amplitude->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 5));
    }
    QVector<double> x, y;
    double largest = 0.0, smallest = INFINITY;
    for (std::size_t i = 0; i < t.amplitude.size(); ++i) {
        const double a = t.amplitude[i];
        x.push_back(double(i + 1));
        y.push_back(a > 0 ? a : NAN);  // log axis: an exact zero is a gap
        if (a > 0) {
            largest = std::max(largest, a);
            smallest = std::min(smallest, a);
        }
    }
    amplitude->setData(x, y, true);
    if (t.penetrationDepth && t.fitLast > t.fitFirst) {
        // The fitted line through the fit range's mean log amplitude.
        double meanLog = 0.0;
        for (std::size_t i = t.fitFirst; i <= t.fitLast; ++i)
            meanLog += std::log(t.amplitude[i - 1]);
        meanLog /= double(t.fitLast - t.fitFirst + 1);
        const double meanI = 0.5 * double(t.fitFirst + t.fitLast);
        QCPGraph* fit = plot.addGraph();
        fit->setName(QString::fromStdString(
            "fit: e-folding ℓ = " + shortNumber(*t.penetrationDepth) + " oscillators"));
        QPen pen(QColor(214, 39, 40), 1.2);
        pen.setStyle(Qt::DashLine);
        fit->setPen(pen);
        QVector<double> fx, fy;
        for (std::size_t i : {t.fitFirst, t.fitLast}) {
            fx.push_back(double(i));
            fy.push_back(std::exp(meanLog - t.decayPerOscillator * (double(i) - meanI)));
        }
        fit->setData(fx, fy, true);
    }
    plot.yAxis->setScaleType(QCPAxis::stLogarithmic);
    plot.yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    plot.yAxis->setNumberFormat(QStringLiteral("eb"));
    plot.yAxis->setNumberPrecision(0);
    const double floor = largest > 0 ? std::max(smallest, largest * 1e-14) : 1e-14;
    plot.yAxis->setRange(floor / 2, largest > 0 ? 2 * largest : 1.0);
    plot.xAxis->setRange(0.5, double(std::max<std::size_t>(t.amplitude.size(), 1)) + 0.5);
    plot.xAxis->setLabel(QStringLiteral("oscillator i"));
    plot.yAxis->setLabel(QStringLiteral("amplitude of Xᵢ at Ω (first harmonic)"));
    plot.legend->setVisible(true);
    plot.axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
    return saveFigure(plot, options, path, error);
}

}  // namespace chainlab::ui
