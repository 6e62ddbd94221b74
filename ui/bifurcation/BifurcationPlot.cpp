#include "BifurcationPlot.hpp"

#include <cmath>
#include <sstream>

#include "Palette.hpp"

namespace chainlab::ui {

namespace {

// Four significant digits: the diagram's title is short.
std::string fourDigits(double v) {
    std::ostringstream out;
    out.precision(4);
    out << v;
    return out.str();
}

std::size_t resolved(std::size_t oscillator, std::size_t n) {
    return oscillator == kLastOscillator ? n : oscillator;
}

}  // namespace

QColor directionColour(SweepDirection direction) {
    // Okabe–Ito blue and vermillion: apart for every kind of colour vision.
    return oscillatorColour(direction == SweepDirection::Up ? 1 : 2, 8);
}

std::string bifurcationFigureTitle(const BifurcationDefinition& d) {
    const std::optional<SweepParameter> p = parseSweepParameter(d.parameter);
    std::string title = "Bifurcation diagram over " + sweepAxisLabel(d.parameter);
    if (!p || p->kind != SweepParameter::Kind::Omega)
        title += ", Ω = " + fourDigits(d.base.excitation.Omega);
    if (!p || p->kind != SweepParameter::Kind::A0)
        title += ", a0 = " + fourDigits(d.base.excitation.a0);
    title += ", n = " + std::to_string(d.base.size());
    if (d.base.friction.enabled) title += ", dry friction μ = " + fourDigits(d.base.friction.mu);
    return title;
}

BifurcationPlot::BifurcationPlot(QWidget* parent) : ClickablePlot(parent) {
    connect(this, &ClickablePlot::itemClicked, this, &BifurcationPlot::cellClicked);
}

void BifurcationPlot::setResult(const BifurcationResult* result) {
    result_ = result;
}

void BifurcationPlot::rebuild() {
    clearGraphs();
    if (result_ == nullptr) {
        title()->setText(QString());
        replot();
        return;
    }
    const BifurcationDefinition& d = result_->definition;
    title()->setText(QString::fromStdString(bifurcationFigureTitle(d)));
    xAxis->setLabel(QString::fromStdString(sweepAxisLabel(d.parameter)));
    yAxis->setLabel(tr("Xᵢ at τ = τₛ + kT (stroboscopic section)"));
    const QCPScatterStyle::ScatterShape shapes[] = {
        QCPScatterStyle::ssDisc, QCPScatterStyle::ssCross, QCPScatterStyle::ssTriangle,
        QCPScatterStyle::ssSquare, QCPScatterStyle::ssDiamond};
    for (const auto* cells : {&result_->upCells, &result_->downCells}) {
        if (cells->empty()) continue;
        const SweepDirection direction =
            cells == &result_->upCells ? SweepDirection::Up : SweepDirection::Down;
        const QColor colour = directionColour(direction);
        for (std::size_t slot = 0; slot < d.oscillators.size(); ++slot) {
            QCPGraph* graph = addGraph();
            graph->setLineStyle(QCPGraph::lsNone);
            graph->setPen(QPen(colour, 1.2));
            // Up as open marks around down's filled ones: where the branches agree both show.
            const QCPScatterStyle::ScatterShape shape = shapes[slot % 5];
            if (direction == SweepDirection::Up) {
                graph->setScatterStyle(QCPScatterStyle(
                    shape == QCPScatterStyle::ssDisc ? QCPScatterStyle::ssCircle : shape, colour,
                    Qt::white, 7.5));
            } else {
                graph->setScatterStyle(QCPScatterStyle(shape, colour, colour, 4.0));
            }
            graph->setName(oscillatorName(resolved(d.oscillators[slot], d.base.size())) + ' ' +
                           QString::fromLatin1(directionName(direction)));
            QVector<double> x, y;
            for (const BifurcationCell& cell : *cells) {
                if (cell.status != CellStatus::Ok || slot >= cell.X.size()) continue;
                for (double X : cell.X[slot]) {
                    x.push_back(cell.value);
                    y.push_back(X);
                }
            }
            graph->setData(x, y);
        }
    }
    if (!userView()) resetView();
    replot();
}

void BifurcationPlot::resetView() {
    rescaleAxes();
    const std::vector<double>& values =
        result_ != nullptr ? result_->definition.values : std::vector<double>{};
    if (!values.empty()) {
        const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
        const double pad = *hi > *lo ? 0.02 * (*hi - *lo) : 0.5;
        xAxis->setRange(*lo - pad, *hi + pad);
    }
    const QCPRange r = yAxis->range();
    const double pad = r.size() > 0 ? 0.05 * r.size() : 0.1;
    yAxis->setRange(r.lower - pad, r.upper + pad);
}

const BifurcationCell* BifurcationPlot::cell(int index) const {
    if (result_ == nullptr || index < 0) return nullptr;
    const auto k = static_cast<std::size_t>(index);
    if (k < result_->upCells.size()) return &result_->upCells[k];
    if (k - result_->upCells.size() < result_->downCells.size())
        return &result_->downCells[k - result_->upCells.size()];
    return nullptr;
}

QPointF BifurcationPlot::pointPixel(int index, std::size_t slot, std::size_t k) const {
    const BifurcationCell* c = cell(index);
    if (c == nullptr || slot >= c->X.size() || k >= c->X[slot].size()) return {NAN, NAN};
    return {xAxis->coordToPixel(c->value), yAxis->coordToPixel(c->X[slot][k])};
}

int BifurcationPlot::cellAt(const QPointF& pixel, double radius) const {
    if (result_ == nullptr) return -1;
    int best = -1;
    double distance = radius;
    const int cells = static_cast<int>(result_->upCells.size() + result_->downCells.size());
    for (int index = 0; index < cells; ++index) {
        const BifurcationCell* c = cell(index);
        if (c->status != CellStatus::Ok) continue;
        const double px = xAxis->coordToPixel(c->value);
        if (std::fabs(px - pixel.x()) > distance) continue;
        for (const std::vector<double>& X : c->X) {
            for (double x : X) {
                const double d = std::hypot(px - pixel.x(), yAxis->coordToPixel(x) - pixel.y());
                if (d <= distance) {
                    distance = d;
                    best = index;
                }
            }
        }
    }
    return best;
}

QString BifurcationPlot::cellDescription(int index) const {
    const BifurcationCell* c = cell(index);
    if (c == nullptr) return QString();
    const QString where =
        QStringLiteral("%1 = %2, %3")
            .arg(QString::fromStdString(sweepAxisLabel(result_->definition.parameter)),
                 QString::number(c->value, 'g', 4),
                 QString::fromLatin1(directionName(c->direction)));
    switch (c->status) {
        case CellStatus::Ok:
            return where + QStringLiteral(": ") +
                   QString::fromStdString(responseLabel(c->response));
        case CellStatus::Failed:
            return where + tr(": failed: %1").arg(QString::fromStdString(c->message));
        case CellStatus::Cancelled:
            return where + tr(": cancelled");
        case CellStatus::Pending:
            break;
    }
    return where + tr(": pending");
}

}  // namespace chainlab::ui
