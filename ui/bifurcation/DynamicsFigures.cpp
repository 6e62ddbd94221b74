#include "DynamicsFigures.hpp"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "BifurcationPlot.hpp"
#include "Palette.hpp"
#include "SweepFigures.hpp"
#include "SweepPlot.hpp"

namespace chainlab::ui {

namespace {

// ", Ω = 1.2, a0 = 0.1, n = 3": the values run (a --set may have changed the preset's).
std::string runValues(const Scenario& scenario, double Omega, std::size_t n) {
    std::string text = ", Ω = " + titleNumber(Omega) +
                       ", a0 = " + titleNumber(scenario.excitation.a0) +
                       ", n = " + std::to_string(n);
    if (scenario.friction.enabled)
        text += ", dry friction μ = " + titleNumber(scenario.friction.mu);
    return text;
}

// The scenario's own title, when it has one, as a second line.
std::string titleLine(const Scenario& scenario) {
    return scenario.title.empty() ? std::string() : "\n" + scenario.title;
}

// The chosen oscillators as 1..n, in order, without repeats; all of them for an empty choice.
std::vector<std::size_t> resolvedOscillators(const std::vector<std::size_t>& chosen,
                                             std::size_t n) {
    std::vector<std::size_t> out;
    for (std::size_t i : chosen) {
        const std::size_t r = i == kLastOscillator ? n : i;
        if (r >= 1 && r <= n && std::find(out.begin(), out.end(), r) == out.end()) out.push_back(r);
    }
    if (chosen.empty()) {
        for (std::size_t i = 1; i <= n; ++i) out.push_back(i);
    }
    return out;
}

void addTitle(QCustomPlot& plot, const std::string& title) {
    plot.plotLayout()->insertRow(0);
    plot.plotLayout()->addElement(0, 0,
                                  new QCPTextElement(&plot, QString::fromStdString(title),
                                                     QFont(plot.font().family(), 11, QFont::Bold)));
}

// A margin around the data, and a unit-free ±0.1 around a single value (a period-1 section).
void padRange(QCPAxis* axis) {
    const QCPRange r = axis->range();
    const double pad = r.size() > 0 ? 0.05 * r.size() : std::max(0.1, 0.05 * std::fabs(r.lower));
    axis->setRange(r.lower - pad, r.upper + pad);
}

}  // namespace

std::string sectionFigureTitle(const Scenario& scenario, const StroboscopicSection& section,
                               const ResponseClassification& response) {
    return "Stroboscopic section" + runValues(scenario, section.Omega, section.n) + ": " +
           responseLabel(response) + titleLine(scenario);
}

std::string spectrumFigureTitle(const Scenario& scenario, const AmplitudeSpectrum& spectrum) {
    return "Amplitude spectrum" + runValues(scenario, spectrum.Omega, spectrum.oscillators()) +
           titleLine(scenario);
}

bool writeSectionPng(const Scenario& scenario, const StroboscopicSection& section,
                     const ResponseClassification& response,
                     const std::vector<std::size_t>& oscillators, const FigureOptions& options,
                     const std::string& path, std::string* error) {
    if (!ensureGuiApplication(error)) return false;
    QCustomPlot plot;
    plot.resize(options.width, options.height);
    addTitle(plot, options.title.empty() ? sectionFigureTitle(scenario, section, response)
                                         : options.title);
    for (std::size_t i : resolvedOscillators(oscillators, section.n)) {
        QCPGraph* graph = plot.addGraph();
        const QColor colour = oscillatorColour(i, section.n);
        graph->setLineStyle(QCPGraph::lsNone);
        graph->setPen(QPen(colour));
        graph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, colour, colour, 6.0));
        graph->setName(oscillatorName(i));
        QVector<double> x, y;
        for (std::size_t k = 0; k < section.points(); ++k) {
            x.push_back(section.X(k, i - 1));
            y.push_back(section.V(k, i - 1));
        }
        graph->setData(x, y);
    }
    plot.xAxis->setLabel(QString::fromStdString(typesetSymbols("X_i at τ = τₛ + kT")));
    plot.yAxis->setLabel(QString::fromStdString(typesetSymbols("X_i′ = dX_i/dτ")));
    plot.legend->setVisible(true);
    plot.rescaleAxes();
    padRange(plot.xAxis);
    padRange(plot.yAxis);
    plot.replot();
    return saveFigure(plot, options, path, error);
}

bool writeBifurcationPng(const BifurcationResult& result, const FigureOptions& options,
                         const std::string& path, std::string* error) {
    if (!ensureGuiApplication(error)) return false;
    BifurcationPlot plot;
    plot.resize(options.width, options.height);
    plot.setResult(&result);
    plot.rebuild();
    return saveFigure(plot, options, path, error);
}

bool writeSpectrumPng(const Scenario& scenario, const AmplitudeSpectrum& spectrum,
                      const std::vector<std::size_t>& oscillators, int harmonics,
                      const FigureOptions& options, const std::string& path, std::string* error) {
    if (!ensureGuiApplication(error)) return false;
    QCustomPlot plot;
    plot.resize(options.width, options.height);
    addTitle(plot, options.title.empty() ? spectrumFigureTitle(scenario, spectrum) : options.title);
    const std::size_t n = spectrum.oscillators();
    const double top = (std::max(harmonics, 1) + 0.5) * spectrum.Omega;
    double largest = 0.0, smallest = INFINITY;
    for (std::size_t i : resolvedOscillators(oscillators, n)) {
        QCPGraph* graph = plot.addGraph();
        QPen pen(oscillatorColour(i, n));
        pen.setWidthF(1.4);
        graph->setPen(pen);
        graph->setName(oscillatorName(i));
        QVector<double> x, y;
        for (std::size_t k = 1; k < spectrum.bins() && spectrum.omega[k] <= top; ++k) {
            const double a = spectrum.amplitude[i - 1][k];
            x.push_back(spectrum.omega[k]);
            y.push_back(a > 0 ? a : NAN);  // log axis: an exact zero is a gap
            if (a > 0) {
                largest = std::max(largest, a);
                smallest = std::min(smallest, a);
            }
        }
        graph->setData(x, y, true);
    }
    plot.yAxis->setScaleType(QCPAxis::stLogarithmic);
    plot.yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    plot.yAxis->setNumberFormat(QStringLiteral("eb"));
    plot.yAxis->setNumberPrecision(0);
    // Rounding noise sits ~1e-16 below the peaks: the axis shows twelve decades at most.
    const double floor = largest > 0 ? std::max(smallest, largest * 1e-12) : 1e-12;
    plot.yAxis->setRange(floor / 2, largest > 0 ? 2 * largest : 1.0);
    plot.xAxis->setRange(0.0, top);
    QPen marker(QColor(120, 120, 120));
    marker.setStyle(Qt::DotLine);
    for (int k = 1; k <= harmonics && spectrum.Omega > 0; ++k) {
        auto* line = new QCPItemStraightLine(&plot);
        line->setPen(marker);
        line->point1->setCoords(k * spectrum.Omega, 1.0);
        line->point2->setCoords(k * spectrum.Omega, 2.0);
        if (harmonics > 20) continue;  // lines only: the labels would overlap
        auto* label = new QCPItemText(&plot);
        label->position->setTypeX(QCPItemPosition::ptPlotCoords);
        label->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
        label->position->setCoords(k * spectrum.Omega, 0.0);
        label->setPositionAlignment(Qt::AlignHCenter | Qt::AlignTop);
        label->setText(k == 1 ? QStringLiteral("Ω") : QStringLiteral("%1Ω").arg(k));
        label->setColor(marker.color());
    }
    plot.xAxis->setLabel(QStringLiteral("ω (1/τ; dotted: the harmonics kΩ)"));
    plot.yAxis->setLabel(
        QString::fromStdString(typesetSymbols("amplitude of X_i (one-sided, units of X)")));
    plot.legend->setVisible(true);
    plot.axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignLeft);
    plot.replot();
    return saveFigure(plot, options, path, error);
}

}  // namespace chainlab::ui
