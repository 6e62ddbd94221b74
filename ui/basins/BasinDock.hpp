// The Basins dock (Analysis → Basins of attraction…): a grid over two initial-state coordinates
// of the main window's scenario (X0.<i>, V0.<i>, X0, V0), each cell run until its attractor is
// identified (core runBasinMap), in the background with a progress bar and Cancel; the map in
// categorical colours with its legend (attractor, period, amplitudes, fraction) and the basin
// boundary. A click on a cell asks the main window to run that initial state live. Exports the
// map as CSV / JSON (as chainlab-cli basins writes them) and PNG. The form, the base scenario
// and the map are saved with the session (toJson / fromJson).
#pragma once

#include "plots/FigureFile.hpp"

#include <QDockWidget>
#include <memory>

#include <nlohmann/json.hpp>

#include "CategoricalMapPlot.hpp"
#include "DockForm.hpp"
#include "DockRun.hpp"
#include "GridAxisFields.hpp"
#include "chainlab/batch/basins.hpp"

class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;

namespace chainlab::ui {

class BasinDock : public QDockWidget {
    Q_OBJECT
  public:
    explicit BasinDock(QWidget* parent = nullptr);
    ~BasinDock() override;

    void setBaseScenario(const Scenario& scenario);
    const Scenario& baseScenario() const { return base_; }

    // The definition the form describes, or the problems with it, each naming its form field.
    Parsed<BasinMapDefinition> definitionFromForm() const;

    bool start();  // false (problems shown under the form) when the form is invalid
    void cancel();
    bool isRunning() const;
    const BasinMap& result() const { return result_; }

    // {"form": {...}, "base": scenario, "result": basinMapToJson or null}. fromJson reads every
    // part before it replaces anything: a bad part leaves the dock as it was.
    nlohmann::json toJson() const;
    bool fromJson(const nlohmann::json& json, QString* error = nullptr);
    void setResult(const BasinMap& map);
    // Fills the form from a definition (its base becomes the base scenario).
    void setDefinition(const BasinMapDefinition& definition);
    // A result file of chainlab-cli basins (basinMapToJson's document) drawn as it is, the form
    // set from its definition; false with the problems (naming the key) and the dock unchanged
    // when it is not one or a map is being computed.
    bool openResult(const nlohmann::json& document, QString* error = nullptr);

    bool exportCsv(const QString& path, QString* error = nullptr) const;
    bool exportJson(const QString& path, QString* error = nullptr) const;
    bool exportPng(const QString& path, const FigureSize& size = FigureSize{900, 600, 96.0}) const;

    CategoricalMapPlot* plot() const { return plot_; }
    QString statusText() const;
    QString problemsText() const;

  signals:
    // The cell's initial state in the base scenario (its own run settings), to run live.
    void runScenarioRequested(const chainlab::Scenario& scenario);
    void finished();  // a run ended (done or cancelled)

  public slots:
    void openCell(int index);

  private:
    using Run = DockRun<BasinMap>;  // runBasinMap on a worker thread
    Scenario base_;
    BasinMap result_;

    GridAxisFields xAxis_;
    GridAxisFields yAxis_;
    QSpinBox* periods_ = nullptr;
    QDoubleSpinBox* settle_ = nullptr;
    QDoubleSpinBox* match_ = nullptr;
    DockControls controls_;  // Run, Cancel, Export, progress, status, problems
    CategoricalMapPlot* plot_ = nullptr;
    std::unique_ptr<Run> run_;  // last: destroyed (cancelled and joined) first

    void buildForm(QWidget* panel);
    void finishRun(BasinMap&& result);
    void showResult();
    nlohmann::json formToJson() const;
    void formFromJson(const nlohmann::json& form);
};

}  // namespace chainlab::ui
