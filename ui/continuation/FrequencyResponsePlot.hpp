// The frequency-response diagram: the amplitude of one oscillator on every branch against the
// continuation parameter, stable stretches solid and unstable ones dashed, events marked and
// lettered (F fold, H Hopf, PD, NS, BP), with two overlays: the up/down sweeps of the
// bifurcation tool (their section points, as the Bifurcation dock draws them) and the running
// simulation's current point. Hovering names a point; clicking one reports it (a drag pans, a
// double-click resets the view).
#pragma once

#include <qcustomplot.h>

#include <optional>

#include "ClickablePlot.hpp"
#include "ResponseDiagram.hpp"
#include "chainlab/batch/bifurcation.hpp"

namespace chainlab::ui {

class FrequencyResponsePlot : public ClickablePlot {
    Q_OBJECT
  public:
    explicit FrequencyResponsePlot(QWidget* parent = nullptr);

    // Read, not copied, on every rebuild(): they must outlive the plot's use of them.
    void setDiagram(const ResponseDiagram* diagram);
    void setSweeps(const BifurcationResult* sweeps);
    void setOscillator(std::size_t oscillator);  // 1-based
    std::size_t oscillator() const { return oscillator_; }
    // The live run's point (parameter value, amplitude of the shown oscillator), or none.
    void setCurrentPoint(std::optional<QPointF> point);
    void rebuild();

    // Points are numbered over all branches: the index of point k of branch b is the sum of the
    // earlier branches' sizes plus k.
    bool pointOf(int index, std::size_t& branch, std::size_t& k) const;
    int pointAt(const QPointF& pixel, double radius = 10.0) const;
    QPointF pointPixel(std::size_t branch, std::size_t k) const;
    QString pointDescription(int index) const;
    // The graphs drawn, by kind, for tests: stretches of stable and unstable branch, event
    // marks, sweep points, the current point.
    int stableGraphs() const { return stableGraphs_; }
    int unstableGraphs() const { return unstableGraphs_; }
    std::vector<double> eventParameters(const std::string& type) const;

  signals:
    void pointClicked(int index);

  protected:
    int itemAt(const QPointF& pixel) const override { return pointAt(pixel); }
    QString itemDescription(int index) const override { return pointDescription(index); }
    void resetView() override;

  private:
    const ResponseDiagram* diagram_ = nullptr;
    const BifurcationResult* sweeps_ = nullptr;
    std::size_t oscillator_ = 1;
    std::optional<QPointF> current_;
    int stableGraphs_ = 0, unstableGraphs_ = 0;
    double amplitudeOf(const ResponsePoint& p) const;
};

}  // namespace chainlab::ui
