#include "SectionPlot.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <algorithm>
#include <cmath>
#include <limits>

#include "Palette.hpp"
#include "live/SimulationController.hpp"

namespace chainlab::ui {

namespace {
constexpr int kBands = 6;  // alpha steps of the fading by age
const QColor kLatestColour(214, 39, 40);
}  // namespace

SectionPlot::SectionPlot(QWidget* parent) : PlotBase(tr("Section"), parent) {
    styleAxes(axisRect(), QStringLiteral("Xᵢ"), QStringLiteral("Xᵢ′ = dXᵢ/dτ"));
    oscillator_ = new OscillatorBox;
    oscillator_->setToolTip(tr("Oscillator whose section (Xᵢ, Xᵢ′) is drawn"));
    phase_ = new QDoubleSpinBox;
    phase_->setRange(0.0, 0.999999);
    phase_->setDecimals(6);
    phase_->setSingleStep(1.0 / 64);
    phase_->setToolTip(
        tr("Phase φ of the section: the points are taken at τ = (k + φ)T. Snapped to the "
           "sampling grid (a whole number of steps T/S into the period), where the samples are "
           "the solver's dense output"));
    skip_ = new QSpinBox;
    skip_->setRange(0, 100000000);
    skip_->setSuffix(tr(" periods"));
    skip_->setToolTip(tr("Skip the transient: points of the first periods k are not drawn"));
    connect(oscillator_, &QComboBox::currentIndexChanged, this, [this] {
        resetView();
        drawPoints(oscillator());
        requestReplot();
    });
    connect(skip_, &QSpinBox::valueChanged, this, [this] {
        resetView();
        drawPoints(oscillator());
        requestReplot();
    });
    connect(phase_, &QDoubleSpinBox::valueChanged, this, &SectionPlot::onPhaseEdited);
    for (int b = 0; b < kBands; ++b) {
        QCPGraph* g = addGraph();
        g->setLineStyle(QCPGraph::lsNone);
        g->removeFromLegend();
        bands_.push_back(g);
    }
    latest_ = addGraph();
    latest_->setLineStyle(QCPGraph::lsNone);
    latest_->setName(tr("latest point"));
    legend->setVisible(true);
    legend->setBrush(QColor(255, 255, 255, 210));
    caption_ = new QCPItemText(this);
    caption_->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
    caption_->position->setType(QCPItemPosition::ptAxisRectRatio);
    caption_->position->setCoords(0.01, 0.01);
    caption_->setTextAlignment(Qt::AlignLeft);
    caption_->setBrush(QColor(255, 255, 255, 200));
    caption_->setPadding(QMargins(4, 2, 4, 2));
    caption_->setText(tr("no section point yet"));
    setToolTip(
        tr("Stroboscopic section: (Xᵢ, Xᵢ′) once per forcing period T at τ = (k + φ)T, "
           "older points lighter, the latest circled. One point: T-periodic; p points: "
           "period-p; a closed curve: quasi-periodic"));
    applyFonts();
}

QWidget* SectionPlot::controls() {
    if (controls_) return controls_;
    controls_ = new QWidget;
    auto* row = new QHBoxLayout(controls_);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(new QLabel(tr("Oscillator:")));
    row->addWidget(oscillator_);
    row->addWidget(new QLabel(tr("phase φ:")));
    row->addWidget(phase_);
    row->addWidget(new QLabel(tr("skip transient:")));
    row->addWidget(skip_);
    row->addStretch();
    return controls_;
}

void SectionPlot::follow(const SimulationController& controller) {
    const SimulationController* c = &controller;
    connect(c, &SimulationController::chunkAppended, this, [this, c](const TraceChunkPtr& chunk) {
        takeGrid(c->store(), c->scenario().run.samplesPerPeriod);
        if (chunk) collect(*chunk);
    });
}

void SectionPlot::clearRun() {
    periods_.clear();
    tau_.clear();
    states_.clear();
    nextIndex_ = 0;
    n_ = 0;
    ++revision_;
    drawPoints(oscillator());
    replot();
}

void SectionPlot::takeGrid(const TraceStore& store, int samplesPerPeriod) {
    store_ = &store;
    const long long S = std::max(1, samplesPerPeriod);
    if (store.n() == n_ && store.gridStep() == h_ && S == S_) return;
    n_ = store.n();
    h_ = store.gridStep();
    S_ = S;
    offset_ = std::llround(phase_->value() * double(S_)) % S_;
    {
        const QSignalBlocker blocker(phase_);
        phase_->setSingleStep(1.0 / double(S_));
        phase_->setValue(double(offset_) / double(S_));
    }
    recollect();
}

void SectionPlot::collect(const TraceChunk& chunk) {
    if (chunk.samples() == 0 || h_ <= 0.0 || S_ <= 0 || chunk.n != n_) return;
    const long long first = std::llround(chunk.tau.front() / h_);
    const long long end = first + static_cast<long long>(chunk.samples());
    long long I = std::max(first, nextIndex_);
    // The first grid index ≥ I that lies φ into a period.
    const long long r = ((I - offset_) % S_ + S_) % S_;
    if (r != 0) I += S_ - r;
    bool added = false;
    for (; I < end; I += S_) {
        const std::size_t s = static_cast<std::size_t>(I - first);
        periods_.push_back((I - offset_) / S_);
        tau_.push_back(chunk.tau[s]);
        states_.insert(states_.end(), chunk.X.begin() + static_cast<std::ptrdiff_t>(s * n_),
                       chunk.X.begin() + static_cast<std::ptrdiff_t>((s + 1) * n_));
        states_.insert(states_.end(), chunk.V.begin() + static_cast<std::ptrdiff_t>(s * n_),
                       chunk.V.begin() + static_cast<std::ptrdiff_t>((s + 1) * n_));
        added = true;
    }
    while (periods_.size() > kMaxPoints) {
        periods_.pop_front();
        tau_.pop_front();
        states_.erase(states_.begin(), states_.begin() + static_cast<std::ptrdiff_t>(2 * n_));
    }
    nextIndex_ = std::max(nextIndex_, end);
    if (added) ++revision_;
}

void SectionPlot::recollect() {
    periods_.clear();
    tau_.clear();
    states_.clear();
    nextIndex_ = 0;
    ++revision_;
    if (!store_) return;
    for (const TraceChunkPtr& c : store_->recentChunks(-std::numeric_limits<double>::infinity()))
        collect(*c);
}

void SectionPlot::onPhaseEdited() {
    if (S_ <= 0) return;
    const long long o = std::llround(phase_->value() * double(S_)) % S_;
    const double snapped = double(o) / double(S_);
    if (std::abs(phase_->value() - snapped) > 1e-12) {
        const QSignalBlocker blocker(phase_);
        phase_->setValue(snapped);
    }
    if (o == offset_) return;
    offset_ = o;
    // Earlier periods at the new phase are gone from the full-resolution store: the points
    // start again from what it holds.
    recollect();
    resetView();
    drawPoints(oscillator());
    requestReplot();
}

std::vector<SectionPlot::Point> SectionPlot::shownPoints() const {
    std::vector<Point> out;
    const std::size_t i = oscillator();
    if (i < 1 || i > n_) return out;
    for (std::size_t p = 0; p < periods_.size(); ++p) {
        if (periods_[p] < skip_->value()) continue;
        out.push_back(
            {periods_[p], tau_[p], states_[2 * n_ * p + i - 1], states_[2 * n_ * p + n_ + i - 1]});
    }
    return out;
}

bool SectionPlot::updateFrom(const Refresh& refresh) {
    const PlotContext& context = refresh.context;
    const std::size_t n = context.n();
    oscillator_->setChain(n, context.chosen.empty() ? n : context.chosen.front());
    if (context.store && context.scenario) {
        // Catches up with whatever the store holds that no chunk signal brought.
        takeGrid(*context.store, context.scenario->run.samplesPerPeriod);
        const double from = (double(nextIndex_) - 0.5) * h_;
        for (const TraceChunkPtr& c : context.store->recentChunks(from)) collect(*c);
    }
    const bool omegaEdited = context.excitation.Omega != context.startExcitation.Omega;
    const std::size_t i = oscillator();
    if (revision_ == drawnRevision_ && i == drawnOscillator_ && skip_->value() == drawnSkip_ &&
        omegaEdited == omegaEdited_)
        return false;
    omegaEdited_ = omegaEdited;
    drawPoints(i);
    return true;
}

void SectionPlot::drawPoints(std::size_t i) {
    ++draws_;
    drawnRevision_ = revision_;
    drawnOscillator_ = i;
    drawnSkip_ = skip_->value();
    const std::vector<Point> points = shownPoints();
    hasData_ = !points.empty();
    for (QCPGraph* g : bands_) g->data()->clear();
    latest_->data()->clear();
    if (i >= 1) {
        const QString x = oscillatorLabel(i);
        xAxis->setLabel(x);
        yAxis->setLabel(QStringLiteral("%1′ = d%1/dτ").arg(x));
    }
    if (points.empty()) {
        caption_->setText(tr("no section point yet"));
        return;
    }
    const QColor base = oscillatorColour(i, std::max<std::size_t>(n_, 1));
    const std::size_t older = points.size() - 1;  // the latest is drawn on its own
    for (int b = 0; b < kBands; ++b) {
        QColor c = base;
        // Oldest band faint, newest opaque.
        c.setAlphaF(static_cast<float>(0.12 + 0.88 * (b + 1) / kBands));
        bands_[static_cast<std::size_t>(b)]->setScatterStyle(
            QCPScatterStyle(QCPScatterStyle::ssDisc, c, c, 4.0 * lineScale()));
        const std::size_t from = older * static_cast<std::size_t>(b) / kBands;
        const std::size_t to = older * static_cast<std::size_t>(b + 1) / kBands;
        QVector<double> px, py;
        for (std::size_t p = from; p < to; ++p) {
            px.push_back(points[p].X);
            py.push_back(points[p].V);
        }
        bands_[static_cast<std::size_t>(b)]->setData(px, py);
    }
    const Point& last = points.back();
    latest_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle,
                                             QPen(kLatestColour, 2.0 * lineScale()),
                                             QColor(214, 39, 40, 90), 11.0 * lineScale()));
    latest_->setData(QVector<double>{last.X}, QVector<double>{last.V});
    caption_->setText(tr("%1 points, τ = (k + %2)·T, k = %3…%4\nlatest: %5 = %6, %5′ = %7")
                          .arg(points.size())
                          .arg(double(offset_) / double(S_), 0, 'g', 4)
                          .arg(points.front().period)
                          .arg(last.period)
                          .arg(oscillatorLabel(i))
                          .arg(last.X, 0, 'g', 6)
                          .arg(last.V, 0, 'g', 6) +
                      (omegaEdited_ ? tr("\nΩ edited live: taken every T = 2π/Ω of the run's "
                                         "start (the sampling grid's)")
                                    : QString()));
    autoRange();
    if (!userView()) {
        // A settled section is one point: show it in a box of a few percent of its size, not
        // magnified down to the solver's rounding.
        for (QCPAxis* axis : {xAxis, yAxis}) {
            const QCPRange r = axis->range();
            const double least = 0.04 * std::max({std::abs(r.lower), std::abs(r.upper), 1e-9});
            if (r.size() < least) axis->setRange(r.center() - least / 2, r.center() + least / 2);
        }
    }
}

}  // namespace chainlab::ui
