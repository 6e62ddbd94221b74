// The Lyapunov dock (Analysis → Lyapunov exponents…, a tab beside the plots): the number of
// exponents m (or the full spectrum for n ≤ 10), the transient and the periods accumulated;
// Run (Ctrl+Return) takes the main window's current scenario and computes in the background
// (LyapunovRun) with a progress bar and Cancel (Esc). The running estimates are plotted against
// the periods accumulated; the table lists the exponents largest first with their convergence
// bands, below it the sum against the time-averaged trace of J (Liouville) and the verdict.
// Settings the core rejects are shown naming the field, and nothing runs. Export: the core's
// `lyapunov --json` document, the running estimates as CSV, the plot as PNG.
#pragma once

#include "plots/FigureFile.hpp"

#include <QDockWidget>
#include <QElapsedTimer>
#include <functional>

#include "DockForm.hpp"
#include "LyapunovPlot.hpp"
#include "LyapunovRun.hpp"
#include "chainlab/model/parsed.hpp"

class QCheckBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace chainlab::ui {

class LyapunovPanel : public QDockWidget {
    Q_OBJECT
  public:
    explicit LyapunovPanel(QWidget* parent = nullptr);

    // Where Run takes its scenario from (the main window's parameter panel).
    void setScenarioSource(std::function<Scenario()> source) { source_ = std::move(source); }

    // The settings the form describes for this scenario, or the problems by form field.
    Parsed<LyapunovSettings> settingsFor(const Scenario& scenario) const;
    bool start();  // false, with the problems shown at the form, when the settings are bad
    void cancel();
    bool isRunning() const { return run_.isRunning(); }
    bool hasResult() const { return !run_.result().exponents.empty(); }
    const LyapunovResult& result() const { return run_.result(); }
    // The scenario of the latest run (whose result() this is).
    const Scenario& scenarioOfResult() const { return scenarioOfRun_; }

    bool exportCsv(const QString& path, QString* error = nullptr) const;
    bool exportJson(const QString& path, QString* error = nullptr) const;
    bool exportPng(const QString& path, QString* error = nullptr,
                   const FigureSize& size = FigureSize{}) const;

    // The widgets, for the main window's shortcuts and the tests.
    QSpinBox* exponentsBox() const { return exponents_; }
    QCheckBox* fullSpectrumBox() const { return fullSpectrum_; }
    QSpinBox* transientBox() const { return transient_; }
    QSpinBox* periodsBox() const { return periods_; }
    QPushButton* runButton() const { return controls_.run; }
    QPushButton* cancelButton() const { return controls_.cancel; }
    QTableWidget* table() const { return table_; }
    LyapunovPlot* plot() const { return plot_; }
    QString problemsText() const;
    QString statusText() const;
    QString summaryText() const;

  signals:
    void finished();  // a run ended (done, cancelled or failed) and its result is shown

  private:
    std::function<Scenario()> source_;
    LyapunovRun run_;
    Scenario scenarioOfRun_;
    QElapsedTimer clock_;
    double wallSeconds_ = 0.0;

    QSpinBox* exponents_ = nullptr;
    QCheckBox* fullSpectrum_ = nullptr;
    QSpinBox* transient_ = nullptr;
    QSpinBox* periods_ = nullptr;
    DockControls controls_;  // Run, Cancel, Export, progress, status, problems
    QTableWidget* table_ = nullptr;
    QLabel* summary_ = nullptr;
    LyapunovPlot* plot_ = nullptr;

    QWidget* buildForm();
    QWidget* fieldWidget(const std::string& field) const;
    void showProblems(const std::vector<Problem>& problems);
    void showProgress(int done, int total);
    void showResult();
};

}  // namespace chainlab::ui
