// The Sweep / Map dock (Analysis → Sweep / Map…): choose one or two parameters with their
// ranges, the oscillators and the Ω rule (fixed, or Eq. 35 per cell); run in the background
// (core runSweep on a worker thread, OpenMP inside) with a progress bar, cells done, elapsed and
// remaining time, and Cancel; results are plotted as cells finish (SweepPlot, MapPlot), a click
// on a point or cell asks the main window to open that scenario, and results are saved with the
// session (toJson/fromJson) or exported as CSV / JSON / PNG / PDF.
#pragma once

#include "plots/FigureFile.hpp"

#include <QDockWidget>
#include <memory>
#include <nlohmann/json.hpp>
#include <utility>

#include "DockForm.hpp"
#include "DockRun.hpp"
#include "MapPlot.hpp"
#include "SweepPlot.hpp"

class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;
class QStackedWidget;

namespace chainlab::ui {

class SweepDock : public QDockWidget {
    Q_OBJECT
  public:
    explicit SweepDock(QWidget* parent = nullptr);
    ~SweepDock() override;

    // The scenario the sweep varies (normally the main window's current one).
    void setBaseScenario(const Scenario& scenario);
    const Scenario& baseScenario() const { return base_; }

    // The definition the form describes, or the problems with it (by field).
    Parsed<SweepDefinition> definitionFromForm() const;
    // Fills the form from a definition (its base becomes the base scenario).
    void setDefinition(const SweepDefinition& definition);

    bool start();  // false (problems shown at the form) when the definition is invalid
    void cancel();
    bool isRunning() const;
    const SweepResult& result() const { return result_; }
    // Shows a finished result (e.g. loaded from a session) without recomputing.
    void setResult(const SweepResult& result);

    // A result file of chainlab-cli sweep / map (sweepResultToJson's document) drawn as it is,
    // the form set from its definition; false with the problems (naming the key) and the dock
    // unchanged when it is not one or a sweep is running.
    bool openResult(const nlohmann::json& document, QString* error = nullptr);

    // Session state: the form and the results (the core sweep JSON), and back.
    nlohmann::json toJson() const;
    bool fromJson(const nlohmann::json& json, QString* error = nullptr);

    bool exportCsv(const QString& path, QString* error = nullptr) const;
    bool exportJson(const QString& path, QString* error = nullptr) const;
    // The plot as PNG, PDF or SVG by the file's extension (savePlotFigure), atomically.
    bool exportFigure(const QString& path, QString* error = nullptr,
                      const FigureSize& size = FigureSize{}) const;
    // The form's definition to the clipboard as a chainlab-cli command line or a Python
    // script; the form's problems shown instead when it has any.
    void copyDefinition(bool python);

    SweepPlot* sweepPlot() const { return sweepPlot_; }
    MapPlot* mapPlot() const { return mapPlot_; }

  signals:
    void openScenarioRequested(const chainlab::Scenario& scenario);
    void finished();  // a run ended (done or cancelled)

  private:
    // runSweep on a worker thread, handing over each finished cell with its index.
    using Run = DockRun<SweepResult, std::pair<std::size_t, SweepCell>>;
    Scenario base_;
    SweepResult result_;

    QComboBox* mode_ = nullptr;
    QComboBox* parameter_[2] = {nullptr, nullptr};
    QDoubleSpinBox* from_[2] = {nullptr, nullptr};
    QDoubleSpinBox* to_[2] = {nullptr, nullptr};
    QDoubleSpinBox* step_[2] = {nullptr, nullptr};
    QComboBox* omegaRule_ = nullptr;
    QLineEdit* oscillators_ = nullptr;
    QSpinBox* lyapunovPeriods_ = nullptr;
    QSpinBox* threads_ = nullptr;
    QComboBox* quantity_ = nullptr;
    DockControls controls_;  // Run, Cancel, Export, progress, status, problems
    QStackedWidget* plots_ = nullptr;
    SweepPlot* sweepPlot_ = nullptr;
    MapPlot* mapPlot_ = nullptr;
    std::unique_ptr<Run> run_;  // last: destroyed (cancelled and joined) first

    void buildForm(QWidget* panel);
    void updateMode();
    void finishRun(SweepResult&& result);
    void replot();
    void openCell(int index);
    QCustomPlot* currentPlot() const;
};

}  // namespace chainlab::ui
