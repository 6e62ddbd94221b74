// The Multistability dock (Analysis → Multistability map…): a grid over two parameters of the
// main window's scenario (a0, Omega, alpha, beta, gamma, mu, eta), in each cell K runs from K
// initial states drawn from a seed (the same in every cell), each run until its attractor is
// identified (core runMultistability), in the background with a progress bar and Cancel; the map
// coloured by the number of distinct periodic attractors reached, with its legend. Exports the
// map as CSV / JSON (as chainlab-cli multistability writes them) and PNG.
#pragma once

#include "plots/FigureFile.hpp"

#include <QDockWidget>
#include <memory>
#include <nlohmann/json.hpp>

#include "CategoricalMapPlot.hpp"
#include "DockForm.hpp"
#include "DockRun.hpp"
#include "GridAxisFields.hpp"
#include "chainlab/batch/multistability.hpp"

class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;

namespace chainlab::ui {

class MultistabilityDock : public QDockWidget {
    Q_OBJECT
  public:
    explicit MultistabilityDock(QWidget* parent = nullptr);
    ~MultistabilityDock() override;

    void setBaseScenario(const Scenario& scenario);
    const Scenario& baseScenario() const { return base_; }

    // The definition the form describes, or the problems with it, each naming its form field.
    Parsed<MultistabilityDefinition> definitionFromForm() const;

    bool start();  // false (problems shown under the form) when the form is invalid
    void cancel();
    bool isRunning() const;
    const MultistabilityMap& result() const { return result_; }
    // Shows a finished map without recomputing.
    void setResult(const MultistabilityMap& map);
    // Fills the form from a definition (its base becomes the base scenario).
    void setDefinition(const MultistabilityDefinition& definition);
    // A result file of chainlab-cli multistability (multistabilityToJson's document) drawn as
    // it is, the form set from its definition; false with the problems (naming the key) and
    // the dock unchanged when it is not one or a map is being computed.
    bool openResult(const nlohmann::json& document, QString* error = nullptr);

    bool exportCsv(const QString& path, QString* error = nullptr) const;
    bool exportJson(const QString& path, QString* error = nullptr) const;
    bool exportPng(const QString& path, const FigureSize& size = FigureSize{900, 600, 96.0}) const;

    CategoricalMapPlot* plot() const { return plot_; }
    QString statusText() const;
    QString problemsText() const;

  signals:
    void finished();  // a run ended (done or cancelled)

  private:
    using Run = DockRun<MultistabilityMap>;  // runMultistability on a worker thread
    Scenario base_;
    MultistabilityMap result_;

    GridAxisFields xAxis_;
    GridAxisFields yAxis_;
    QSpinBox* starts_ = nullptr;
    QSpinBox* seed_ = nullptr;
    QDoubleSpinBox* boxX_ = nullptr;
    QDoubleSpinBox* boxV_ = nullptr;
    QSpinBox* periods_ = nullptr;
    DockControls controls_;  // Run, Cancel, Export, progress, status, problems
    CategoricalMapPlot* plot_ = nullptr;
    std::unique_ptr<Run> run_;  // last: destroyed (cancelled and joined) first

    void buildForm(QWidget* panel);
    void finishRun(MultistabilityMap&& result);
};

}  // namespace chainlab::ui
