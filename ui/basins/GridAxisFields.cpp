#include "GridAxisFields.hpp"

#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>

#include "DockForm.hpp"

namespace chainlab::ui {

GridAxisFields addGridAxisRow(QFormLayout* form, const QString& label, const QString& nameTip,
                              const GridAxisDefaults& defaults, const char* key) {
    GridAxisFields f;
    f.name = new QLineEdit(defaults.name);
    f.name->setToolTip(nameTip);
    f.from = numberBox(defaults.from);
    f.to = numberBox(defaults.to);
    f.count = new QSpinBox;
    f.count->setRange(1, 4096);
    f.count->setValue(defaults.count);
    f.count->setToolTip(
        QCoreApplication::translate("GridAxisFields", "Evenly spaced values, the ends included"));
    const QString prefix = QString::fromLatin1(key);
    f.name->setObjectName(prefix + QStringLiteral("Name"));
    f.from->setObjectName(prefix + QStringLiteral("From"));
    f.to->setObjectName(prefix + QStringLiteral("To"));
    f.count->setObjectName(prefix + QStringLiteral("Count"));
    auto* row = new QHBoxLayout;
    row->addWidget(f.name);
    row->addWidget(f.from);
    row->addWidget(new QLabel(QStringLiteral("…")));
    row->addWidget(f.to);
    row->addWidget(f.count);
    form->addRow(label, row);
    return f;
}

std::vector<double> evenValues(double from, double to, int count) {
    std::vector<double> values;
    for (int k = 0; k < count; ++k) {
        values.push_back(count == 1 ? from : from + (to - from) * k / (count - 1));
    }
    return values;
}

SweepAxis gridAxis(const GridAxisFields& fields) {
    return {fields.name->text().trimmed().toStdString(),
            evenValues(fields.from->value(), fields.to->value(), fields.count->value())};
}

bool gridAxisReversed(const GridAxisFields& fields) {
    return fields.to->value() < fields.from->value();
}

void showGridAxis(const SweepAxis& a, const GridAxisFields& fields) {
    fields.name->setText(QString::fromStdString(a.parameter));
    if (a.values.empty()) return;
    fields.from->setValue(a.values.front());
    fields.to->setValue(a.values.back());
    fields.count->setValue(static_cast<int>(a.values.size()));
}

void gridAxisToJson(const GridAxisFields& fields, const std::string& key, nlohmann::json& form) {
    form[key] = fields.name->text().toStdString();
    form[key + "_from"] = fields.from->value();
    form[key + "_to"] = fields.to->value();
    form[key + "_count"] = fields.count->value();
}

void gridAxisFromJson(const nlohmann::json& form, const std::string& key,
                      const GridAxisFields& fields) {
    if (!form.is_object()) return;
    const auto entry = [&](const std::string& name) -> const nlohmann::json* {
        const auto it = form.find(name);
        return it == form.end() ? nullptr : &*it;
    };
    if (const auto* j = entry(key); j && j->is_string())
        fields.name->setText(QString::fromStdString(j->get<std::string>()));
    if (const auto* j = entry(key + "_from"); j && j->is_number())
        fields.from->setValue(j->get<double>());
    if (const auto* j = entry(key + "_to"); j && j->is_number())
        fields.to->setValue(j->get<double>());
    if (const auto* j = entry(key + "_count"); j && j->is_number_integer())
        fields.count->setValue(j->get<int>());
}

}  // namespace chainlab::ui
