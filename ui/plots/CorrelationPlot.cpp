#include "CorrelationPlot.hpp"

#include <algorithm>

#include "Palette.hpp"

namespace chainlab::ui {

CorrelationPlot::CorrelationPlot(QWidget* parent) : PlotBase(tr("Correlation"), parent) {
    styleAxes(axisRect(), QStringLiteral("Δτ/T"), QStringLiteral("rᵢ₀(Δτ)  (Eq. 39)"));
    xAxis->setRange(0.0, 1.0);
    legend->setVisible(true);
    legend->setBrush(QColor(255, 255, 255, 210));
    axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignRight);
    summary_ = new QCPItemText(this);
    summary_->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
    summary_->position->setType(QCPItemPosition::ptAxisRectRatio);
    summary_->position->setCoords(0.01, 0.01);
    summary_->setTextAlignment(Qt::AlignLeft);
    summary_->setBrush(QColor(255, 255, 255, 200));
    summary_->setPadding(QMargins(4, 2, 4, 2));
    summary_->setText(tr("waiting for the steady window…"));
    applyFonts();
}

void CorrelationPlot::clearRun() {
    clearPlottables();
    drawn_ = nullptr;
    hasData_ = false;
    summary_->setText(tr("waiting for the steady window…"));
    replot();
}

bool CorrelationPlot::updateFrom(const Refresh& refresh) {
    const AnalysisResult* result = refresh.context.analysis.get();
    if (result == drawn_) return false;
    drawn_ = result;
    clearPlottables();
    hasData_ = false;
    if (!result || result->curves.empty()) {
        summary_->setText(tr("waiting for the steady window…"));
        return true;
    }
    const std::size_t n = refresh.context.n();
    QStringList lines;
    lines
        << tr("window τ ∈ [%1, %2]").arg(result->tauFrom, 0, 'f', 1).arg(result->tauTo, 0, 'f', 1);
    for (std::size_t k = 0; k < result->curves.size(); ++k) {
        const std::size_t i = result->curveOscillators[k];
        const CorrelationCurve& c = result->curves[k];
        QCPGraph* g = addGraph();
        g->setName(oscillatorLabel(i) + QStringLiteral(" vs X₀"));
        g->setPen(curvePen(oscillatorColour(i, n), 1.5));
        g->setData(QVector<double>(c.shift.begin(), c.shift.end()),
                   QVector<double>(c.r.begin(), c.r.end()), true);
        // The maximum, as a filled dot on its own graph.
        QCPGraph* peak = addGraph();
        peak->removeFromLegend();
        peak->setLineStyle(QCPGraph::lsNone);
        peak->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, oscillatorColour(i, n),
                                              oscillatorColour(i, n), 8 * lineScale()));
        peak->setData(QVector<double>{c.dtauMax}, QVector<double>{c.rMax});
        lines << QStringLiteral("%1: Δτ_max/T = %2, r_max = %3")
                     .arg(oscillatorLabel(i))
                     .arg(c.dtauMax, 0, 'g', 4)
                     .arg(c.rMax, 0, 'g', 4);
        hasData_ = hasData_ || !c.r.empty();
    }
    summary_->setText(lines.join(QLatin1Char('\n')));
    if (!userView()) {
        rescaleAxes(true);
        xAxis->setRange(0.0, 1.0);
        const QCPRange r = yAxis->range();
        yAxis->setRange(r.lower - 0.08 * r.size(), r.upper + 0.3 * r.size());
    }
    return true;
}

}  // namespace chainlab::ui
