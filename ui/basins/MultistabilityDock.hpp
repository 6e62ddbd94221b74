// The Multistability dock (Analysis → Multistability map…): a grid over two parameters of the
// main window's scenario (a0, Omega, alpha, beta, gamma, mu, eta), in each cell K runs from K
// initial states drawn from a seed (the same in every cell), each run until its attractor is
// identified (core runMultistability), in the background with a progress bar and Cancel; the map
// coloured by the number of distinct periodic attractors reached, with its legend. Exports the
// map as CSV / JSON (as chainlab-cli multistability writes them) and PNG.
#pragma once

#include "plots/FigureFile.hpp"

#include <QDockWidget>
#include <QTimer>
#include <memory>

#include "CategoricalMapPlot.hpp"
#include "chainlab/batch/multistability.hpp"

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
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

    bool exportCsv(const QString& path, QString* error = nullptr) const;
    bool exportJson(const QString& path, QString* error = nullptr) const;
    bool exportPng(const QString& path, const FigureSize& size = FigureSize{900, 600, 96.0}) const;

    CategoricalMapPlot* plot() const { return plot_; }
    QString statusText() const;
    QString problemsText() const;

  signals:
    void finished();  // a run ended (done or cancelled)

  private:
    struct Run;
    std::unique_ptr<Run> run_;
    Scenario base_;
    MultistabilityMap result_;
    QTimer poll_;

    QLineEdit* xName_ = nullptr;
    QDoubleSpinBox* xFrom_ = nullptr;
    QDoubleSpinBox* xTo_ = nullptr;
    QSpinBox* xCount_ = nullptr;
    QLineEdit* yName_ = nullptr;
    QDoubleSpinBox* yFrom_ = nullptr;
    QDoubleSpinBox* yTo_ = nullptr;
    QSpinBox* yCount_ = nullptr;
    QSpinBox* starts_ = nullptr;
    QSpinBox* seed_ = nullptr;
    QDoubleSpinBox* boxX_ = nullptr;
    QDoubleSpinBox* boxV_ = nullptr;
    QSpinBox* periods_ = nullptr;
    QPushButton* runButton_ = nullptr;
    QPushButton* cancelButton_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* status_ = nullptr;
    QLabel* problems_ = nullptr;
    CategoricalMapPlot* plot_ = nullptr;

    void buildForm(QWidget* panel);
    void pollRun();
    void finishRun();
    void chooseAndExport(const QString& kind);
};

}  // namespace chainlab::ui
