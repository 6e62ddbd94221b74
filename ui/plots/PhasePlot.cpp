#include "PhasePlot.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <algorithm>

#include "Palette.hpp"

namespace chainlab::ui {

namespace {
constexpr int kSegments = 8;                     // alpha steps of the fading window
constexpr std::size_t kMaxPhaseOscillators = 8;  // oscillators drawn at once
}  // namespace

PhasePlot::PhasePlot(QWidget* parent) : PlotBase(tr("Phase portrait"), parent) {
    styleAxes(axisRect(), QStringLiteral("Xᵢ"), QStringLiteral("dXᵢ/dτ"));
    periods_ = new QSpinBox;
    periods_->setRange(1, 1000);
    periods_->setValue(4);
    periods_->setSuffix(tr(" periods"));
    periods_->setToolTip(tr("Fading window: the last periods drawn, the latest brightest"));
    connect(periods_, &QSpinBox::valueChanged, this, [this] {
        forgetDrawn(false);
        resetView();
    });
    legend->setVisible(true);
    legend->setBrush(QColor(255, 255, 255, 210));
    limitChosen(kMaxPhaseOscillators);
    skipUnchangedTrace();
    applyFonts();
}

QWidget* PhasePlot::controls() {
    if (controls_) return controls_;
    controls_ = new QWidget;
    auto* row = new QHBoxLayout(controls_);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(new QLabel(tr("Fading window:")));
    row->addWidget(periods_);
    row->addStretch();
    return controls_;
}

void PhasePlot::clearRun() {
    clearPlottables();
    curves_.clear();
    forgetDrawn(true);
    hasData_ = false;
    replot();
}

bool PhasePlot::updateFrom(const Refresh& refresh) {
    const TraceStore& store = *refresh.context.store;
    const std::vector<std::size_t>& chosen = refresh.chosen;
    const std::size_t n = store.n();
    if (refresh.change == TraceChange::Chosen) {
        clearPlottables();
        curves_.clear();
        for (std::size_t i : chosen) {
            const QColor base = oscillatorColour(i, n);
            for (int s = 0; s < kSegments; ++s) {
                auto* curve = new LiveCurve(xAxis, yAxis);
                QColor c = base;
                // Oldest segment faint, newest opaque.
                c.setAlphaF(static_cast<float>(0.08 + 0.92 * (s + 1) / kSegments));
                curve->setPen(curvePen(c, s == kSegments - 1 ? 1.8 : 1.3));
                if (s == kSegments - 1)
                    curve->setName(oscillatorLabel(i));
                else
                    curve->removeFromLegend();
                curves_.push_back(curve);
            }
        }
    }
    const double tauFrom =
        store.lastTau() - periods_->value() * refresh.context.excitation.period();
    // No decimation: X and dX/dτ must stay paired sample by sample.
    const std::vector<TraceCurve> x = store.positions(tauFrom, chosen, 0);
    const std::vector<TraceCurve> v = store.velocities(tauFrom, chosen, 0);
    hasData_ = false;
    for (std::size_t k = 0; k < chosen.size(); ++k) {
        const std::size_t count = x[k].t.size();
        for (int s = 0; s < kSegments; ++s) {
            // Overlapping by one sample so the segments join.
            const std::size_t from = count * static_cast<std::size_t>(s) / kSegments;
            const std::size_t to =
                std::min(count, count * static_cast<std::size_t>(s + 1) / kSegments + 1);
            QVector<double> px, py;
            for (std::size_t j = from; j < to; ++j) {
                px.push_back(x[k].y[j]);
                py.push_back(v[k].y[j]);
            }
            curves_[k * kSegments + static_cast<std::size_t>(s)]->setData(px, py);
        }
        hasData_ = hasData_ || count > 1;
    }
    autoRange();
    return true;
}

}  // namespace chainlab::ui
