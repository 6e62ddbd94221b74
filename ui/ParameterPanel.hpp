// The parameter panel: edits one Scenario (chain, excitation, friction, initial state, run
// settings) with spin boxes and sliders, validates on every edit with core::validate() and
// marks each problem at its field with the reason. Values loaded from a preset or a session
// are kept exactly unless the user edits them, so save → open restores the same scenario.
#pragma once

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QStackedWidget>
#include <QWidget>
#include <map>
#include <string>

#include "chainlab/model/model.hpp"

class QFormLayout;

namespace chainlab::ui {

class NumberField;
class SliderField;
class ChainTable;
class FrictionLawPlot;

class ParameterPanel : public QWidget {
    Q_OBJECT
  public:
    explicit ParameterPanel(QWidget* parent = nullptr);

    void setScenario(const Scenario& scenario);  // no edited() signal
    Scenario scenario() const;
    // The problems of the current entries, as marked at the fields.
    const std::vector<Problem>& problems() const { return problems_; }
    bool isValid() const { return problems_.empty(); }
    // Text shown at a field (for tests): the error label's text, empty when fine.
    QString problemAt(const std::string& field) const;

    void setFriction(const Friction& friction);  // emits edited() when it changes anything
    void setRunForever(bool runForever);
    bool runForever() const { return forever_->isChecked(); }
    void setLiveStatus(const QString& text);

    // Direct access for tests and the main window's shortcuts.
    NumberField* omegaField() const;
    NumberField* a0Field() const;
    QSpinBox* nField() const { return n_; }
    QLineEdit* initialVelocityField() const { return initialVelocity_; }
    QPushButton* inPhaseButton() const { return toInPhase_; }
    QPushButton* antiPhaseButton() const { return toAntiPhase_; }

  signals:
    void edited();
    void runForeverChanged(bool runForever);
    void frictionEdited(const chainlab::Friction& friction);

  private:
    QWidget* buildChainGroup();
    QWidget* buildExcitationGroup();
    QWidget* buildFrictionGroup();
    QWidget* buildInitialGroup();
    QWidget* buildRunGroup();
    // Adds a form row whose field carries an error label underneath; `field` is the
    // validate() name (or prefix) it answers for.
    void addRow(QFormLayout* form, const QString& label, QWidget* widget, const std::string& field,
                const QString& tip);
    void userEdited();
    void revalidate();
    void updateKindPage();
    void updatePredictions();

    Scenario base_;
    std::vector<double> initialX_;
    std::vector<double> initialV_;
    std::vector<Problem> problems_;
    bool filling_ = false;

    QComboBox* kind_;
    QSpinBox* n_;
    QStackedWidget* kindPages_;
    SliderField* alpha_;
    SliderField* beta_;
    SliderField* gamma_;
    ChainTable* links_;
    ChainTable* dimensional_;
    NumberField* g_;
    QLabel* scales_;
    SliderField* a0_;
    SliderField* Omega_;
    QPushButton* toInPhase_;
    QPushButton* toAntiPhase_;
    QLabel* predictions_;
    QLabel* liveStatus_;
    QCheckBox* friction_;
    SliderField* mu_;
    NumberField* eta_;
    FrictionLawPlot* law_;
    QLineEdit* initial_;
    QLineEdit* initialVelocity_;
    NumberField* tauEnd_;
    QCheckBox* forever_;
    QSpinBox* samples_;
    NumberField* rtol_;
    NumberField* atol_;
    QComboBox* method_;
    QSpinBox* window_;
    QLabel* generalProblems_;

    struct FieldMark {
        QWidget* widget;
        QLabel* label;
    };
    std::map<std::string, FieldMark> marks_;
};

}  // namespace chainlab::ui
