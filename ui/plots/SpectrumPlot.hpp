// Amplitude spectrum |X̂_i(ω)| of one oscillator over the steady window (the last K whole
// periods of the live run, spectrum.hpp: the bins fall on the harmonics kΩ), on a log scale,
// with the harmonics marked and labelled "Ω", "2Ω", … and the largest peaks listed. Computed by
// the live analysis off the GUI thread; redrawn whenever it delivers.
#pragma once

#include "OscillatorBox.hpp"
#include "PlotBase.hpp"
#include "chainlab/analyse/spectrum.hpp"

namespace chainlab::ui {

class SpectrumPlot : public PlotBase {
    Q_OBJECT
  public:
    explicit SpectrumPlot(QWidget* parent = nullptr);
    void clearRun() override;
    bool hasData() const override { return hasData_; }
    QWidget* controls();

    std::size_t oscillator() const { return oscillator_->oscillator(); }
    void setOscillator(std::size_t i) { oscillator_->setOscillator(i); }
    // What is drawn: the analysis' spectrum (null before one), its peaks for the oscillator
    // shown (largest first), the labels of the harmonics marked.
    const AmplitudeSpectrum* spectrum() const { return drawn_ ? &drawn_->spectrum : nullptr; }
    const std::vector<SpectralPeak>& peaks() const { return peaks_; }
    const QStringList& harmonicLabels() const { return harmonicLabels_; }
    QString peakText() const { return peakList_->text(); }
    quint64 draws() const { return draws_; }  // redraws done (none while hidden)

  protected:
    bool updateFrom(const Refresh& refresh) override;

  private:
    void drawSpectrum();
    void clearHarmonics();

    OscillatorBox* oscillator_;
    QWidget* controls_ = nullptr;
    QCPGraph* curve_ = nullptr;
    QCPGraph* peakDots_ = nullptr;
    QCPItemText* peakList_ = nullptr;
    std::vector<QCPAbstractItem*> harmonicItems_;
    QStringList harmonicLabels_;
    std::vector<SpectralPeak> peaks_;
    AnalysisResultPtr drawn_;
    std::size_t drawnOscillator_ = 0;
    quint64 draws_ = 0;
    bool hasData_ = false;
};

// "Ω", "2Ω", "3Ω", … for the harmonic h ≥ 1.
QString harmonicLabel(int h);

}  // namespace chainlab::ui
