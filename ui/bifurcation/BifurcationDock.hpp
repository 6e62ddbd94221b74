// The Bifurcation dock (Analysis → Bifurcation diagram…): one parameter swept up, down or both
// ways from the main window's scenario, each value continued from the end state of the previous
// one (core runBifurcation), with its stroboscopic section after a transient. It runs in the
// background (a worker thread) with a progress bar, cells done, elapsed and remaining time, and
// Cancel; the diagram (BifurcationPlot) fills in as cells finish. A click on a dot asks the main
// window to open that cell's scenario: the parameter at the cell's value and the initial state
// at the cell's end state, so that running it continues on the same branch. The form and the
// result are saved with the session (toJson/fromJson), or exported as CSV / JSON / PNG / PDF.
#pragma once

#include "plots/FigureFile.hpp"

#include <QDockWidget>
#include <memory>
#include <nlohmann/json.hpp>

#include "BifurcationPlot.hpp"
#include "DockForm.hpp"
#include "DockRun.hpp"
#include "chainlab/batch/bifurcation.hpp"

class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;

namespace chainlab::ui {

class BifurcationDock : public QDockWidget {
    Q_OBJECT
  public:
    explicit BifurcationDock(QWidget* parent = nullptr);
    ~BifurcationDock() override;

    // The scenario the diagram starts from (normally the main window's current one).
    void setBaseScenario(const Scenario& scenario);
    const Scenario& baseScenario() const { return base_; }

    // The definition the form describes, or the problems with it, each naming its form field.
    Parsed<BifurcationDefinition> definitionFromForm() const;
    // Fills the form from a definition (its base becomes the base scenario); the values are set
    // as from / to / count.
    void setDefinition(const BifurcationDefinition& definition);

    bool start();  // false (problems shown under the form) when the form is invalid
    void cancel();
    bool isRunning() const;
    const BifurcationResult& result() const { return result_; }
    // Shows a finished result (e.g. from a session) without recomputing.
    void setResult(const BifurcationResult& result);

    // Session state: the form, the base scenario and the result (core bifurcation JSON).
    nlohmann::json toJson() const;
    bool fromJson(const nlohmann::json& json, QString* error = nullptr);

    bool exportCsv(const QString& path, QString* error = nullptr) const;
    bool exportJson(const QString& path, QString* error = nullptr) const;
    // Shows a result exported as JSON (here or by `chainlab-cli bifurcation --json`).
    bool loadJson(const QString& path, QString* error = nullptr);
    // The same from the parsed document: drawn as it is, the form set from its definition;
    // false with the problems (naming the key) and the dock unchanged otherwise.
    bool openResult(const nlohmann::json& document, QString* error = nullptr);
    bool exportPng(const QString& path, const FigureSize& size = FigureSize{}) const;
    bool exportPdf(const QString& path, const FigureSize& size = FigureSize{}) const;

    BifurcationPlot* plot() const { return plot_; }
    QString statusText() const;
    QString problemsText() const;

  signals:
    void openScenarioRequested(const chainlab::Scenario& scenario);
    void finished();  // a run ended (done or cancelled)

  public slots:
    // Cell `index` as BifurcationPlot numbers them (up first, then down).
    void openCell(int index);

  private:
    // runBifurcation on a worker thread, handing over each finished cell.
    using Run = DockRun<BifurcationResult, BifurcationCell>;
    Scenario base_;
    BifurcationResult result_;
    // Cells of each direction placed so far: a direction reports its cells in order.
    std::size_t upPlaced_ = 0, downPlaced_ = 0;

    QComboBox* parameter_ = nullptr;
    QDoubleSpinBox* from_ = nullptr;
    QDoubleSpinBox* to_ = nullptr;
    QComboBox* spacing_ = nullptr;  // by step or by count
    QDoubleSpinBox* step_ = nullptr;
    QSpinBox* count_ = nullptr;
    QComboBox* direction_ = nullptr;
    QLineEdit* oscillators_ = nullptr;
    QSpinBox* transient_ = nullptr;
    QSpinBox* points_ = nullptr;
    QDoubleSpinBox* phase_ = nullptr;
    DockControls controls_;  // Run, Cancel, Export, progress, status, problems
    BifurcationPlot* plot_ = nullptr;
    std::unique_ptr<Run> run_;  // last: destroyed (cancelled and joined) first

    void buildForm(QWidget* panel);
    void updateSpacing();
    void placeCells(std::vector<BifurcationCell>& cells);
    void finishRun(BifurcationResult&& result);
    void showFailures();
    nlohmann::json formToJson() const;
    void formFromJson(const nlohmann::json& form);
};

}  // namespace chainlab::ui
