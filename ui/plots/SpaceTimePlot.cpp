#include "SpaceTimePlot.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <algorithm>
#include <limits>

#include "SpaceTimeLayer.hpp"
#include "live/SimulationController.hpp"

namespace chainlab::ui {

namespace {

constexpr std::size_t kPendingBytes = 16u << 20;

std::vector<const TraceChunk*> chunkPointers(const std::vector<TraceChunkPtr>& chunks) {
    std::vector<const TraceChunk*> pointers;
    pointers.reserve(chunks.size());
    for (const TraceChunkPtr& c : chunks) pointers.push_back(c.get());
    return pointers;
}

}  // namespace

SpaceTimePlot::SpaceTimePlot(QWidget* parent) : PlotBase(tr("Space–time"), parent) {
    styleAxes(axisRect(), QStringLiteral("τ"), tr("oscillator i"));
    layer_ = std::make_unique<SpaceTimeLayer>(*this, axisRect(), 0, 0);
    periods_ = new QSpinBox;
    periods_->setRange(1, 100000);
    periods_->setValue(20);
    periods_->setSuffix(tr(" periods"));
    periods_->setToolTip(tr("The τ window shown: the latest periods T = 2π/Ω of the run"));
    connect(periods_, &QSpinBox::valueChanged, this, [this] {
        if (store_) takeGrid(*store_, S_);
        resetView();
        drawGrid();
        requestReplot();
    });
    setToolTip(
        tr("Xᵢ(τ) along the chain: red above rest, blue below. For long chains each cell is "
           "the largest |Xᵢ| of the oscillators and samples it covers"));
    applyFonts();
}

SpaceTimePlot::~SpaceTimePlot() = default;

QWidget* SpaceTimePlot::controls() {
    if (controls_) return controls_;
    controls_ = new QWidget;
    auto* row = new QHBoxLayout(controls_);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(new QLabel(tr("Window:")));
    row->addWidget(periods_);
    row->addStretch();
    return controls_;
}

void SpaceTimePlot::follow(const SimulationController& controller) {
    const SimulationController* c = &controller;
    connect(c, &SimulationController::chunkAppended, this, [this, c](const TraceChunkPtr& chunk) {
        takeGrid(c->store(), c->scenario().run.samplesPerPeriod);
        if (!chunk || !grid_) return;
        pending_.push_back(chunk);
        pendingSamples_ += chunk->samples();
        pendingBytes_ += chunk->samples() * (2 + 2 * chunk->n) * sizeof(double);
        // What waits is what the store holds anyway (and at most a few megabytes of a long
        // chain). Before the store lets go of the oldest of them they are folded if the tab is
        // on screen, and let go too if not.
        if (pendingSamples_ < c->store().recentSamples() && pendingBytes_ <= kPendingBytes) return;
        if (!visibleRegion().isEmpty()) {
            foldPending();
            return;
        }
        if (!behind_) {
            behind_ = true;
            behindFrom_ = c->store().receivedSamples() - pendingSamples_;
        }
        pending_.clear();
        pendingSamples_ = pendingBytes_ = 0;
    });
}

void SpaceTimePlot::catchUp(const TraceStore& store) {
    if (behind_ && grid_) {
        behind_ = false;
        pending_.clear();
        pendingSamples_ = pendingBytes_ = 0;
        if (store.receivedSamples() - store.recentSamples() > behindFrom_) {
            makeGrid(store);
        } else {
            foldHeld(store);  // the accumulator skips the samples it has
        }
    }
    foldPending();
}

void SpaceTimePlot::foldHeld(const TraceStore& store) {
    grid_->add(chunkPointers(store.recentChunks(-std::numeric_limits<double>::infinity())));
}

void SpaceTimePlot::foldPending() {
    if (grid_ && !pending_.empty()) grid_->add(chunkPointers(pending_));
    pending_.clear();
    pendingSamples_ = pendingBytes_ = 0;
}

void SpaceTimePlot::clearRun() {
    grid_.reset();
    pending_.clear();
    pendingSamples_ = pendingBytes_ = 0;
    behind_ = false;
    n_ = 0;
    layer_->clear();
    hasData_ = false;
    drawnColumns_ = ~std::size_t(0);
    replot();
}

void SpaceTimePlot::takeGrid(const TraceStore& store, int samplesPerPeriod) {
    store_ = &store;
    const int S = std::max(1, samplesPerPeriod);
    if (grid_ && store.n() == n_ && store.gridStep() == h_ && S == S_ &&
        periods_->value() == gridPeriods_) {
        return;
    }
    n_ = store.n();
    h_ = store.gridStep();
    S_ = S;
    gridPeriods_ = periods_->value();
    makeGrid(store);
}

void SpaceTimePlot::makeGrid(const TraceStore& store) {
    // The new grid is filled from the store, which holds what waits.
    pending_.clear();
    pendingSamples_ = pendingBytes_ = 0;
    behind_ = false;
    drawnColumns_ = ~std::size_t(0);
    if (n_ == 0) {
        grid_.reset();
        return;
    }
    const std::size_t window = std::size_t(gridPeriods_) * std::size_t(S_);
    const std::size_t perColumn = samplesPerColumnFor(window, kColumns);
    grid_ = std::make_unique<SpaceTimeAccumulator>(n_, kBins, perColumn, 0.0,
                                                   (window + perColumn - 1) / perColumn);
    // The store's oldest sample is the run's sample received − held.
    grid_->alignColumns(store.receivedSamples() - store.recentSamples());
    foldHeld(store);
}

bool SpaceTimePlot::updateFrom(const Refresh& refresh) {
    const PlotContext& context = refresh.context;
    if (context.store && context.scenario && !context.store->empty()) {
        // Catches up with whatever the store holds that no chunk signal brought (the
        // accumulator skips the samples it has).
        takeGrid(*context.store, context.scenario->run.samplesPerPeriod);
        catchUp(*context.store);
        if (grid_) {
            const double from = context.store->lastTau() - double(S_) * h_;
            for (const TraceChunkPtr& c : context.store->recentChunks(from)) grid_->add(*c);
        }
    }
    if (grid_ && grid_->completedColumns() == drawnColumns_) return false;
    drawGrid();
    return true;
}

void SpaceTimePlot::drawGrid() {
    ++draws_;
    if (!grid_ || grid_->columns().empty()) {
        layer_->clear();
        hasData_ = false;
        drawnColumns_ = grid_ ? grid_->completedColumns() : ~std::size_t(0);
        return;
    }
    drawnColumns_ = grid_->completedColumns();
    layer_->show(grid_->columns(), grid_->n());
    hasData_ = true;
    if (!userView()) {
        const auto& columns = grid_->columns();
        xAxis->setRange(columns.front().tauFrom, columns.back().tauTo);
        yAxis->setRange(0.5, double(grid_->n()) + 0.5);
    }
}

}  // namespace chainlab::ui
