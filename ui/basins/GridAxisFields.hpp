// The four fields of one axis of a basin or multistability grid — the swept name, from, to and
// the number of values — as one row of a dock's form, with what the docks do with them: read the
// axis, show a saved one, and keep them in the session.
#pragma once

#include <QString>
#include <nlohmann/json.hpp>
#include <string>

#include "chainlab/batch/sweep_definition.hpp"

class QDoubleSpinBox;
class QFormLayout;
class QLineEdit;
class QSpinBox;

namespace chainlab::ui {

struct GridAxisFields {
    QLineEdit* name = nullptr;
    QDoubleSpinBox* from = nullptr;
    QDoubleSpinBox* to = nullptr;
    QSpinBox* count = nullptr;
};

// The defaults of an axis row: what is swept, over which range, at how many values.
struct GridAxisDefaults {
    QString name;
    double from = 0.0;
    double to = 1.0;
    int count = 41;
};

// Adds the row "label: name from … to count" to form. The fields' object names are `key` +
// Name / From / To / Count ("xName", …), which the dock tests look up.
GridAxisFields addGridAxisRow(QFormLayout* form, const QString& label, const QString& nameTip,
                              const GridAxisDefaults& defaults, const char* key);

// count values evenly spaced from..to, the ends included (from alone when count is 1).
std::vector<double> evenValues(double from, double to, int count);

// The axis the fields describe: the trimmed name and its evenly spaced values.
SweepAxis gridAxis(const GridAxisFields& fields);
// True when to < from: a form problem, not an empty axis.
bool gridAxisReversed(const GridAxisFields& fields);
// Shows a's name, and its ends and count when it has values.
void showGridAxis(const SweepAxis& a, const GridAxisFields& fields);

// The fields in a session's form object under `key`, key_from, key_to, key_count; a missing or
// mistyped key leaves its field as it is.
void gridAxisToJson(const GridAxisFields& fields, const std::string& key, nlohmann::json& form);
void gridAxisFromJson(const nlohmann::json& form, const std::string& key,
                      const GridAxisFields& fields);

}  // namespace chainlab::ui
