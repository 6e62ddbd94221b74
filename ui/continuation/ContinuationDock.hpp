// The Frequency response dock (Analysis → Frequency response…): the branches of steady states
// of the main window's scenario continued in one parameter by pseudo-arclength continuation,
// either of the slow flow's equilibria (core continueSteadyStates: folds, Hopf and branch
// points) or of the full equations' periodic orbits (core continueOrbits: folds, period
// doublings, Neimark–Sacker points), drawn by FrequencyResponsePlot with the Bifurcation
// dock's up/down sweeps and the running simulation's point over it. It runs in the background
// with progress and Cancel. Clicking a branch point opens that state in the main window and
// runs it, and shows the Floquet multipliers of its orbit on the unit circle (for a slow-flow
// point, the orbit shot from its state off the GUI thread; the slow flow's eigenvalues when
// shooting does not converge). The form, the base scenario and the branches are saved with the
// session (toJson / fromJson).
#pragma once

#include "plots/FigureFile.hpp"

#include <QDockWidget>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "DockForm.hpp"
#include "DockRun.hpp"
#include "FrequencyResponsePlot.hpp"
#include "MultiplierPlot.hpp"
#include "ResponseDiagram.hpp"
#include "chainlab/nonlinear/steady_state_continuation.hpp"

class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

namespace chainlab::ui {

class ContinuationDock : public QDockWidget {
    Q_OBJECT
  public:
    explicit ContinuationDock(QWidget* parent = nullptr);
    ~ContinuationDock() override;

    void setBaseScenario(const Scenario& scenario);
    const Scenario& baseScenario() const { return base_; }

    // The form's parameter, interval and method; problems name the form's fields.
    struct Request {
        std::string parameter;
        double from = 0.0, to = 0.0;
        std::string method = "slowflow";  // or "orbit"
    };
    Parsed<Request> requestFromForm() const;
    void setRequest(const std::string& parameter, double from, double to,
                    const std::string& method = "slowflow");

    bool start();  // false (problems shown under the form) when the form or scenario is invalid
    void cancel();
    bool isRunning() const;
    bool waitForRun(int msecs);  // for tests and scripts: until the run and its display end

    const SteadyStateContinuationResult& result() const { return result_; }
    const OrbitContinuationResult& orbitResult() const { return orbitResult_; }
    const ResponseDiagram& diagram() const { return diagram_; }
    FrequencyResponsePlot* plot() const { return plot_; }
    MultiplierPlot* spectrumPlot() const { return spectrum_; }
    QString statusText() const;
    QString problemsText() const;

    // The Bifurcation dock's sweeps drawn over the branches (null: none).
    void setSweeps(const BifurcationResult* sweeps);
    // The running simulation's point: its scenario's parameter value and the analysed amplitude
    // of the shown oscillator (none while nothing is analysed).
    void setLiveSummary(const Scenario& running, const SteadyStateSummary* summary);

    // {"form": {"parameter", "from", "to", "method", "oscillator"}, "base": scenario, "result":
    // steadyStateContinuationToJson or orbitContinuationToJson, or null}. fromJson checks every
    // part before it replaces anything, and redraws the saved branches without computing.
    nlohmann::json toJson() const;
    bool fromJson(const nlohmann::json& json, QString* error = nullptr);
    // A result file of chainlab-cli continue (--method slowflow or orbit) drawn as it is, the
    // form and the base scenario set from it; false with the problems (naming the key) and the
    // dock unchanged when it is not one or a continuation is running.
    bool openResult(const nlohmann::json& document, QString* error = nullptr);

    bool exportCsv(const QString& path, QString* error = nullptr) const;
    bool exportJson(const QString& path, QString* error = nullptr) const;
    bool exportPng(const QString& path, QString* error = nullptr,
                   const FigureSize& size = FigureSize{}) const;
    // Waits for the spectrum of the last clicked point (tests).
    bool waitForSpectrum(int msecs);

  signals:
    void openScenarioRequested(const chainlab::Scenario& scenario);
    void finished();

  public slots:
    void openPoint(int index);

  private:
    // What a run computed (one of the two, by its method) and how far it is.
    struct Branches {
        SteadyStateContinuationResult slowFlow;
        OrbitContinuationResult orbits;
    };
    struct Progress {
        std::size_t points = 0;
        double at = 0.0;  // the parameter of the last point
    };
    using Run = DockRun<Branches, NoUpdate, Progress>;
    // The periodic orbit at a clicked slow-flow point, shot from its state.
    using SpectrumRun = DockRun<PeriodicOrbit>;
    Scenario base_;
    Request runRequest_;  // of the latest run
    SteadyStateContinuationResult result_;
    OrbitContinuationResult orbitResult_;
    ResponseDiagram diagram_;
    // The clicked point's slow-flow eigenvalues (shown if shooting fails) and where it is.
    std::vector<std::complex<double>> spectrumEigenvalues_;
    QString spectrumWhere_;
    QComboBox* parameter_ = nullptr;
    QDoubleSpinBox *from_ = nullptr, *to_ = nullptr;
    QComboBox* method_ = nullptr;
    QSpinBox* oscillator_ = nullptr;
    DockControls controls_;  // Run, Cancel, Export, status, problems
    FrequencyResponsePlot* plot_ = nullptr;
    MultiplierPlot* spectrum_ = nullptr;
    std::optional<Scenario> running_;
    std::optional<SteadyStateSummary> liveSummary_;
    std::unique_ptr<Run> run_;  // last: destroyed (cancelled and joined) first
    std::unique_ptr<SpectrumRun> spectrumRun_;

    void buildForm(QWidget* panel);
    std::string formParameter() const;
    void finishRun(Branches&& branches, bool cancelled);
    void showResult(const std::string& method, double from, double to, bool cancelled);
    void showSpectrum(const PeriodicOrbit& orbit);
    void updateCurrentPoint();
};

}  // namespace chainlab::ui
