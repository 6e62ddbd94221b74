#include "SweepFigures.hpp"

#include <QApplication>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "MapPlot.hpp"
#include "Palette.hpp"
#include "SweepPlot.hpp"
#include "plots/FigureFile.hpp"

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
        case SweepQuantity::Period:
            return "period";
    }
    return "?";
}

std::string sweepQuantityLabel(SweepQuantity q) {
    switch (q) {
        case SweepQuantity::DtauMax:
            return typesetSymbols("Δτ_max/T (X_i vs X_0)");
        case SweepQuantity::RMax:
            return typesetSymbols("r_max (X_i vs X_0)");
        case SweepQuantity::Amplitude:
            return "amplitude (half peak-to-peak)";
        case SweepQuantity::Range:
            return typesetSymbols("ΔX_i = X_i^max − X_i^min");
        case SweepQuantity::DtauMaxNeighbour:
            return typesetSymbols("Δτ_max/T (X_i vs X_i−1)");
        case SweepQuantity::RMaxNeighbour:
            return typesetSymbols("r_max (X_i vs X_i−1)");
        case SweepQuantity::Period:
            return "response period p (0: not periodic)";
    }
    return "";
}

namespace {

// Unicode subscript (X_…) and superscript (^…) forms of the characters the labels use.
const char* subscriptOf(char c) {
    static const char* const digits[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
    if (c >= '0' && c <= '9') return digits[c - '0'];
    if (c == 'i') return "ᵢ";
    if (c == 'n') return "ₙ";
    return nullptr;
}

const char* superscriptOf(char c) {
    static const char* const digits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
    if (c >= '0' && c <= '9') return digits[c - '0'];
    switch (c) {
        case '(':
            return "⁽";
        case ')':
            return "⁾";
        case 'm':
            return "ᵐ";
        case 'a':
            return "ᵃ";
        case 'x':
            return "ˣ";
        case 'i':
            return "ⁱ";
        case 'n':
            return "ⁿ";
        default:
            return nullptr;
    }
}

bool isTokenChar(char c) {
    return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || c == '(' || c == ')';
}

}  // namespace

std::string titleNumber(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
}

std::string typesetSymbols(const std::string& plain) {
    static const std::string kMinus = "−";  // U+2212, as core writes X_i−1
    std::string out;
    std::size_t k = 0;
    while (k < plain.size()) {
        const char c = plain[k];
        const bool sub = c == '_' && k > 0 && plain[k - 1] == 'X';
        const bool super = c == '^';
        if (!sub && !super) {
            out += c;
            ++k;
            continue;
        }
        // The token after the mark: letters, digits and (for superscripts) parentheses.
        std::size_t end = k + 1;
        while (end < plain.size() && isTokenChar(plain[end]) &&
               (super || (plain[end] != '(' && plain[end] != ')')))
            ++end;
        std::string token;
        bool typeset = end > k + 1;
        for (std::size_t j = k + 1; j < end && typeset; ++j) {
            const char* form = sub ? subscriptOf(plain[j]) : superscriptOf(plain[j]);
            if (form == nullptr)
                typeset = false;
            else
                token += form;
        }
        // "X_i−1": the neighbour's index, one subscript.
        if (typeset && sub && plain.compare(end, kMinus.size(), kMinus) == 0 &&
            end + kMinus.size() < plain.size() && plain[end + kMinus.size()] == '1') {
            token += "₋₁";
            end += kMinus.size() + 1;
        }
        if (!typeset) {
            out += c;
            ++k;
            continue;
        }
        out += token;
        k = end;
    }
    return out;
}

std::string sweepAxisLabel(const std::string& parameter) {
    const std::optional<SweepParameter> p = parseSweepParameter(parameter);
    return typesetSymbols(p ? sweepParameterSymbol(*p) : parameter);
}

std::string sweepFigureTitle(const SweepDefinition& d) {
    std::string title = d.isMap() ? "Map of " : "Sweep of ";
    bool nSwept = false, omegaSwept = false;
    for (std::size_t a = 0; a < d.axes.size(); ++a) {
        if (a > 0) title += " × ";
        title += sweepAxisLabel(d.axes[a].parameter);
        const std::optional<SweepParameter> p = parseSweepParameter(d.axes[a].parameter);
        nSwept = nSwept || (p && p->kind == SweepParameter::Kind::N);
        omegaSwept = omegaSwept || (p && p->kind == SweepParameter::Kind::Omega);
    }
    if (d.omegaRule == OmegaRule::AntiPhasePrediction)
        title += ", Ω at the anti-phase prediction";
    else if (!omegaSwept)
        title += ", Ω = " + titleNumber(d.base.excitation.Omega);
    if (!nSwept) title += ", n = " + std::to_string(d.base.size());
    if (d.base.friction.enabled) title += ", dry friction μ = " + titleNumber(d.base.friction.mu);
    return title;
}

bool sweepQuantityFromName(const std::string& name, SweepQuantity& quantity) {
    for (SweepQuantity q : kSweepQuantities) {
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
        case SweepQuantity::Period:
            return cell.response ? static_cast<double>(cell.response->period) : NAN;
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

bool saveFigure(QCustomPlot& plot, const FigureOptions& options, const std::string& path,
                std::string* error) {
    return savePlotFigure(plot, FigureSize{options.width, options.height, options.dpi}, path,
                          error);
}

bool writeSweepPng(const SweepResult& result, const FigureOptions& options, const std::string& path,
                   std::string* error) {
    if (!ensureGuiApplication(error)) return false;
    SweepPlot plot;
    plot.resize(options.width, options.height);
    plot.setResult(&result);
    plot.setOptions(options);
    plot.rebuild();
    return saveFigure(plot, options, path, error);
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
    return saveFigure(plot, options, path, error);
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
    // Crimson: apart from the oscillators' Okabe–Ito colours and the black of the axes.
    const QColor markColour(200, 0, 60);
    for (const Curve& c : curves) {
        if (c.style == Curve::kMarks) {
            QCPGraph* g = plot.addGraph();
            g->setLineStyle(QCPGraph::lsNone);
            g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, markColour, markColour, 7));
            g->removeFromLegend();
            g->setData(QVector<double>(c.x.begin(), c.x.end()),
                       QVector<double>(c.y.begin(), c.y.end()), true);
            for (std::size_t k = 0; k < c.x.size() && k < c.y.size(); ++k) {
                auto* text = new QCPItemText(&plot);
                text->position->setCoords(c.x[k], c.y[k]);
                text->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
                text->setPadding(QMargins(5, 0, 0, 3));
                text->setText(QString::fromStdString(c.label));
                text->setColor(markColour);
                text->setFont(QFont(plot.font().family(), 8, QFont::Bold));
            }
            continue;
        }
        QCPGraph* g = plot.addGraph();
        QPen pen(c.oscillator == 0 ? exciterColour() : oscillatorColour(c.oscillator, c.n));
        pen.setWidthF(1.6);
        pen.setStyle(styles[std::abs(c.style) % 3]);
        g->setPen(pen);
        g->setName(QString::fromStdString(c.label));
        if (c.label.empty()) g->removeFromLegend();  // a further piece of a labelled curve
        g->setData(QVector<double>(c.x.begin(), c.x.end()), QVector<double>(c.y.begin(), c.y.end()),
                   true);
    }
    plot.xAxis->setLabel(QString::fromStdString(xLabel));
    plot.yAxis->setLabel(QString::fromStdString(yLabel));
    plot.legend->setVisible(true);
    plot.rescaleAxes();
    if (options.yMax > options.yMin) plot.yAxis->setRange(options.yMin, options.yMax);
    plot.replot();
    return saveFigure(plot, options, path, error);
}

}  // namespace chainlab::ui
