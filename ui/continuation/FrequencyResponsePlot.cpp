#include "FrequencyResponsePlot.hpp"

#include <algorithm>
#include <cmath>

#include "Palette.hpp"
#include "SweepFigures.hpp"

namespace chainlab::ui {

FrequencyResponsePlot::FrequencyResponsePlot(QWidget* parent) : ClickablePlot(parent) {
    connect(this, &ClickablePlot::itemClicked, this, &FrequencyResponsePlot::pointClicked);
}

void FrequencyResponsePlot::setDiagram(const ResponseDiagram* diagram) {
    diagram_ = diagram;
}
void FrequencyResponsePlot::setSweeps(const BifurcationResult* sweeps) {
    sweeps_ = sweeps;
}
void FrequencyResponsePlot::setOscillator(std::size_t oscillator) {
    oscillator_ = std::max<std::size_t>(1, oscillator);
}
void FrequencyResponsePlot::setCurrentPoint(std::optional<QPointF> point) {
    current_ = point;
}

double FrequencyResponsePlot::amplitudeOf(const ResponsePoint& p) const {
    return oscillator_ - 1 < p.amplitude.size() ? p.amplitude[oscillator_ - 1] : NAN;
}

void FrequencyResponsePlot::rebuild() {
    clearPlottables();
    clearItems();
    stableGraphs_ = unstableGraphs_ = 0;
    const QString symbol =
        diagram_ != nullptr
            ? QString::fromStdString(continuationParameterSymbol(diagram_->parameter))
            : QStringLiteral("Ω");
    const QString who = QString::fromStdString(typesetSymbols("X_" + std::to_string(oscillator_)));
    xAxis->setLabel(symbol);
    yAxis->setLabel(tr("amplitude of %1").arg(who));
    title()->setText(
        diagram_ == nullptr || diagram_->empty()
            ? tr("Frequency response (no branches yet)")
            : tr("Frequency response of %1 over %2 (%3)")
                  .arg(who, symbol,
                       diagram_->method == "slowflow" ? tr("slow flow") : tr("periodic orbits")));
    const QColor branchColour = oscillatorColour(1, 8);
    bool stableNamed = false, unstableNamed = false;
    if (diagram_ != nullptr) {
        for (const ResponseBranch& branch : diagram_->branches) {
            // Stretches of one stability, each sharing its end point with the next so the
            // curve has no gaps.
            std::size_t k = 0;
            while (k < branch.points.size()) {
                const bool stable = branch.points[k].stable;
                QVector<double> x, y;
                std::size_t j = k;
                while (j < branch.points.size() && branch.points[j].stable == stable) {
                    x.push_back(branch.points[j].parameter);
                    y.push_back(amplitudeOf(branch.points[j]));
                    ++j;
                }
                if (j < branch.points.size()) {
                    x.push_back(branch.points[j].parameter);
                    y.push_back(amplitudeOf(branch.points[j]));
                }
                QCPCurve* curve = new QCPCurve(xAxis, yAxis);  // in arclength order: folds
                curve->setData(x, y);
                curve->setPen(
                    QPen(branchColour, stable ? 2.0 : 1.4, stable ? Qt::SolidLine : Qt::DashLine));
                bool& named = stable ? stableNamed : unstableNamed;
                curve->setName(stable ? tr("stable") : tr("unstable"));
                if (named) curve->removeFromLegend();
                named = true;
                ++(stable ? stableGraphs_ : unstableGraphs_);
                k = j;
            }
        }
        // Events: one graph per type, lettered.
        std::vector<std::string> types;
        for (const ResponseEventMark& e : diagram_->events) {
            if (std::find(types.begin(), types.end(), e.type) == types.end())
                types.push_back(e.type);
        }
        int shape = 0;
        const QCPScatterStyle::ScatterShape shapes[] = {
            QCPScatterStyle::ssDiamond, QCPScatterStyle::ssSquare, QCPScatterStyle::ssTriangle,
            QCPScatterStyle::ssStar, QCPScatterStyle::ssCrossSquare};
        for (const std::string& type : types) {
            QCPGraph* graph = addGraph();
            graph->setLineStyle(QCPGraph::lsNone);
            const QColor colour = oscillatorColour(2 + shape, 8);
            graph->setScatterStyle(QCPScatterStyle(shapes[shape % 5], colour, colour, 9));
            graph->setName(QString::fromStdString(eventAbbreviation(type) + ": " + type));
            QVector<double> x, y;
            for (const ResponseEventMark& e : diagram_->events) {
                if (e.type != type || e.branch >= diagram_->branches.size()) continue;
                const auto& points = diagram_->branches[e.branch].points;
                if (e.index >= points.size()) continue;
                x.push_back(e.parameter);
                y.push_back(amplitudeOf(points[e.index]));
                auto* label = new QCPItemText(this);
                label->position->setCoords(e.parameter, y.back());
                label->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
                label->setText(QString::fromStdString(" " + eventAbbreviation(type)));
                label->setColor(colour);
            }
            graph->setData(x, y);
            ++shape;
        }
    }
    if (sweeps_ != nullptr) {
        const std::size_t n = sweeps_->definition.base.size();
        std::size_t slot = sweeps_->definition.oscillators.size();
        for (std::size_t j = 0; j < sweeps_->definition.oscillators.size(); ++j) {
            const std::size_t o = sweeps_->definition.oscillators[j];
            if ((o == kLastOscillator ? n : o) == oscillator_) slot = j;
        }
        if (slot < sweeps_->definition.oscillators.size()) {
            for (const auto* cells : {&sweeps_->upCells, &sweeps_->downCells}) {
                const bool up = cells == &sweeps_->upCells;
                QCPGraph* graph = addGraph();
                graph->setLineStyle(QCPGraph::lsNone);
                const QColor colour = oscillatorColour(up ? 3 : 4, 8);
                graph->setScatterStyle(QCPScatterStyle(
                    up ? QCPScatterStyle::ssCircle : QCPScatterStyle::ssDisc, colour, 5));
                graph->setName(up ? tr("sweep up (|Xᵢ| at the section)")
                                  : tr("sweep down (|Xᵢ| at the section)"));
                QVector<double> x, y;
                for (const BifurcationCell& cell : *cells) {
                    if (cell.status != CellStatus::Ok || slot >= cell.X.size()) continue;
                    // The section's largest |X|, about the amplitude of a harmonic response
                    // when the section phase is near its peak, a lower bound otherwise.
                    double m = 0;
                    for (std::size_t k = 0; k < cell.X[slot].size(); ++k) {
                        const double V = k < cell.V[slot].size() ? cell.V[slot][k] : 0.0;
                        const double Omega = sweeps_->definition.base.excitation.Omega;
                        m = std::max(m, std::hypot(cell.X[slot][k], V / Omega));
                    }
                    x.push_back(cell.value);
                    y.push_back(m);
                }
                graph->setData(x, y);
            }
        }
    }
    if (current_) {
        QCPGraph* graph = addGraph();
        graph->setLineStyle(QCPGraph::lsNone);
        graph->setScatterStyle(
            QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(Qt::black, 2.0), Qt::yellow, 12));
        graph->setName(tr("running simulation"));
        graph->setData({current_->x()}, {current_->y()});
    }
    if (!userView()) resetView();
    replot();
}

void FrequencyResponsePlot::resetView() {
    rescaleAxes();
    if (diagram_ != nullptr && !diagram_->empty()) {
        const double lo = std::min(diagram_->from, diagram_->to);
        const double hi = std::max(diagram_->from, diagram_->to);
        const double pad = hi > lo ? 0.02 * (hi - lo) : 0.5;
        xAxis->setRange(lo - pad, hi + pad);
    }
    const QCPRange r = yAxis->range();
    yAxis->setRange(std::min(0.0, r.lower), r.upper + (r.size() > 0 ? 0.08 * r.size() : 0.1));
}

bool FrequencyResponsePlot::pointOf(int index, std::size_t& branch, std::size_t& k) const {
    if (diagram_ == nullptr || index < 0) return false;
    auto left = static_cast<std::size_t>(index);
    for (std::size_t b = 0; b < diagram_->branches.size(); ++b) {
        const std::size_t size = diagram_->branches[b].points.size();
        if (left < size) {
            branch = b;
            k = left;
            return true;
        }
        left -= size;
    }
    return false;
}

QPointF FrequencyResponsePlot::pointPixel(std::size_t branch, std::size_t k) const {
    if (diagram_ == nullptr || branch >= diagram_->branches.size() ||
        k >= diagram_->branches[branch].points.size()) {
        return {NAN, NAN};
    }
    const ResponsePoint& p = diagram_->branches[branch].points[k];
    return {xAxis->coordToPixel(p.parameter), yAxis->coordToPixel(amplitudeOf(p))};
}

int FrequencyResponsePlot::pointAt(const QPointF& pixel, double radius) const {
    if (diagram_ == nullptr) return -1;
    int best = -1, index = 0;
    double distance = radius;
    for (std::size_t b = 0; b < diagram_->branches.size(); ++b) {
        for (std::size_t k = 0; k < diagram_->branches[b].points.size(); ++k, ++index) {
            const QPointF at = pointPixel(b, k);
            const double d = std::hypot(at.x() - pixel.x(), at.y() - pixel.y());
            if (d <= distance) {
                distance = d;
                best = index;
            }
        }
    }
    return best;
}

QString FrequencyResponsePlot::pointDescription(int index) const {
    std::size_t b = 0, k = 0;
    if (!pointOf(index, b, k)) return QString();
    const ResponsePoint& p = diagram_->branches[b].points[k];
    QString text =
        QStringLiteral("%1 = %2: amplitude %3, %4")
            .arg(QString::fromStdString(continuationParameterSymbol(diagram_->parameter)),
                 QString::number(p.parameter, 'g', 6), QString::number(amplitudeOf(p), 'g', 5),
                 p.stable ? tr("stable") : tr("unstable"));
    if (!p.event.empty()) text += QStringLiteral(" (%1)").arg(QString::fromStdString(p.event));
    return text + tr(" — click to run it");
}

std::vector<double> FrequencyResponsePlot::eventParameters(const std::string& type) const {
    std::vector<double> out;
    if (diagram_ == nullptr) return out;
    for (const ResponseEventMark& e : diagram_->events) {
        if (e.type == type) out.push_back(e.parameter);
    }
    return out;
}

}  // namespace chainlab::ui
