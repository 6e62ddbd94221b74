#include "SpectrumPlot.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <algorithm>
#include <cmath>

#include "Palette.hpp"

namespace chainlab::ui {

namespace {
constexpr int kMaxHarmonics = 40;        // lines marked, up to the Nyquist frequency
constexpr std::size_t kListed = 6;       // peaks printed on the plot (all in the tooltip)
constexpr double kPeakFloor = 1e-6;      // peaks listed: at least this fraction of the largest
constexpr double kShownHarmonics = 8.5;  // default view: ω up to this many Ω
const QColor kHarmonicColour(120, 120, 120);

QString peakName(const SpectralPeak& p) {
    if (p.isHarmonic) return harmonicLabel(static_cast<int>(std::lround(p.harmonic)));
    return QStringLiteral("%1 Ω").arg(p.harmonic, 0, 'g', 4);
}
}  // namespace

QString harmonicLabel(int h) {
    return h == 1 ? QStringLiteral("Ω") : QStringLiteral("%1Ω").arg(h);
}

SpectrumPlot::SpectrumPlot(QWidget* parent) : PlotBase(tr("Spectrum"), parent) {
    styleAxes(axisRect(), QStringLiteral("ω (τ⁻¹)"), QStringLiteral("amplitude |X\u0302ᵢ(ω)|"));
    yAxis->setScaleType(QCPAxis::stLogarithmic);
    yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    yAxis->setNumberFormat(QStringLiteral("eb"));
    yAxis->setNumberPrecision(0);
    oscillator_ = new OscillatorBox;
    oscillator_->setToolTip(tr("Oscillator whose spectrum is drawn"));
    connect(oscillator_, &QComboBox::currentIndexChanged, this, [this] {
        resetView();
        drawSpectrum();
        requestReplot();
    });
    curve_ = addGraph();
    curve_->setLineStyle(QCPGraph::lsLine);
    peakDots_ = addGraph();
    peakDots_->setLineStyle(QCPGraph::lsNone);
    peakDots_->setName(tr("peaks"));
    legend->setVisible(true);
    legend->setBrush(QColor(255, 255, 255, 210));
    axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignRight);
    peakList_ = new QCPItemText(this);
    peakList_->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
    peakList_->position->setType(QCPItemPosition::ptAxisRectRatio);
    peakList_->position->setCoords(0.01, 0.99);
    peakList_->setTextAlignment(Qt::AlignLeft);
    peakList_->setBrush(QColor(255, 255, 255, 200));
    peakList_->setPadding(QMargins(4, 2, 4, 2));
    peakList_->setText(tr("waiting for the steady window…"));
    setToolTip(
        tr("Amplitude spectrum over the last K whole periods (the analysis window): the "
           "bins fall on the harmonics kΩ, marked by the dashed lines"));
    applyFonts();
}

QWidget* SpectrumPlot::controls() {
    if (controls_) return controls_;
    controls_ = new QWidget;
    auto* row = new QHBoxLayout(controls_);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(new QLabel(tr("Oscillator:")));
    row->addWidget(oscillator_);
    row->addStretch();
    return controls_;
}

void SpectrumPlot::clearRun() {
    drawn_.reset();
    drawSpectrum();
    replot();
}

bool SpectrumPlot::updateFrom(const Refresh& refresh) {
    const PlotContext& context = refresh.context;
    const std::size_t n = context.n();
    oscillator_->setChain(n, context.chosen.empty() ? n : context.chosen.front());
    if (context.analysis == drawn_ && oscillator() == drawnOscillator_) return false;
    drawn_ = context.analysis;
    drawSpectrum();
    return true;
}

void SpectrumPlot::clearHarmonics() {
    for (QCPAbstractItem* item : harmonicItems_) removeItem(item);
    harmonicItems_.clear();
    harmonicLabels_.clear();
}

void SpectrumPlot::drawSpectrum() {
    ++draws_;
    const std::size_t i = oscillator();
    drawnOscillator_ = i;
    curve_->data()->clear();
    peakDots_->data()->clear();
    clearHarmonics();
    peaks_.clear();
    hasData_ = false;
    if (i >= 1) {
        // X, a combining circumflex, then the subscript of oscillatorLabel.
        yAxis->setLabel(QStringLiteral("amplitude |X\u0302%1(ω)|").arg(oscillatorLabel(i).mid(1)));
        curve_->setName(oscillatorLabel(i));
    }
    const AmplitudeSpectrum* s = spectrum();
    if (!s || s->bins() < 3 || i < 1 || i > s->oscillators()) {
        peakList_->setText(tr("waiting for the steady window…"));
        return;
    }
    const std::size_t n = s->oscillators();
    const std::vector<double>& a = s->amplitude[i - 1];
    const QColor colour = oscillatorColour(i, n);
    curve_->setPen(curvePen(colour, 1.3));
    QVector<double> w, y;
    double largest = 0.0, smallest = INFINITY;
    for (std::size_t k = 0; k < s->bins(); ++k) {
        if (!(a[k] > 0.0)) continue;  // a log axis has no place for 0
        w.push_back(s->omega[k]);
        y.push_back(a[k]);
        if (k > 0) largest = std::max(largest, a[k]);
        smallest = std::min(smallest, a[k]);
    }
    curve_->setData(w, y, true);
    hasData_ = !w.isEmpty();

    peaks_ = spectralPeaks(*s, i - 1, kPeakFloor);
    QVector<double> pw, pa;
    QStringList lines, all;
    for (const SpectralPeak& p : peaks_) {
        pw.push_back(p.omega);
        pa.push_back(p.amplitude);
        const QString line = QStringLiteral("%1  ω = %2: %3")
                                 .arg(peakName(p))
                                 .arg(p.omega, 0, 'g', 5)
                                 .arg(p.amplitude, 0, 'g', 5);
        if (static_cast<std::size_t>(lines.size()) < kListed) lines << line;
        all << line;
    }
    peakDots_->setScatterStyle(
        QCPScatterStyle(QCPScatterStyle::ssDisc, colour, colour, 6.0 * lineScale()));
    peakDots_->setData(pw, pa);
    peakList_->setText(tr("%1, %2 periods:\n").arg(oscillatorLabel(i)).arg(s->periods) +
                       (lines.isEmpty() ? tr("no peak") : lines.join(QLatin1Char('\n'))));
    setToolTip(tr("Peaks of %1 at least %2 of the largest, over the last %3 periods:\n%4")
                   .arg(oscillatorLabel(i))
                   .arg(kPeakFloor, 0, 'g', 2)
                   .arg(s->periods)
                   .arg(all.join(QLatin1Char('\n'))));

    // The harmonics kΩ up to the Nyquist frequency.
    const double top = s->omega.back();
    for (int h = 1; h <= kMaxHarmonics && h * s->Omega <= top * (1 + 1e-12); ++h) {
        const double at = h * s->Omega;
        auto* line = new QCPItemStraightLine(this);
        line->setClipAxisRect(axisRect());
        line->point1->setCoords(at, 1.0);
        line->point2->setCoords(at, 10.0);
        line->setPen(QPen(kHarmonicColour, lineScale(), Qt::DashLine));
        harmonicItems_.push_back(line);
        auto* label = new QCPItemText(this);
        label->setClipAxisRect(axisRect());
        label->position->setTypeX(QCPItemPosition::ptPlotCoords);
        label->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
        label->position->setAxisRect(axisRect());
        label->position->setCoords(at, 0.01);
        label->setPositionAlignment(Qt::AlignHCenter | Qt::AlignTop);
        label->setText(harmonicLabel(h));
        label->setColor(kHarmonicColour.darker(130));
        harmonicItems_.push_back(label);
        harmonicLabels_ << harmonicLabel(h);
    }

    if (!userView() && largest > 0.0) {
        xAxis->setRange(0.0, std::min(top, kShownHarmonics * s->Omega));
        // Down to the rounding floor of the transform at most: below, only noise.
        yAxis->setRange(std::max(smallest, largest * 1e-13) / 2.0, largest * 5.0);
    }
}

}  // namespace chainlab::ui
