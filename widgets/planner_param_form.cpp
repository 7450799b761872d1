// SPDX-License-Identifier: GPL-3.0-or-later
#include "planner_param_form.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLocale>
#include <QSpinBox>
#include <algorithm>
#include <climits>
#include <cmath>

namespace pdm::gui {
namespace {

QString labelFor(const std::string& name) {
  QString s = QString::fromStdString(name);
  s.replace(QLatin1Char('_'), QLatin1Char(' '));
  if (!s.isEmpty()) s[0] = s[0].toUpper();
  return s;
}

int clampInt(double v) {
  return static_cast<int>(std::clamp(v, double(INT_MIN), double(INT_MAX)));
}

}  // namespace

PlannerParamForm::PlannerParamForm(QWidget* parent) : QWidget(parent), form_(new QFormLayout(this)) {
  form_->setContentsMargins(0, 0, 0, 0);
}

void PlannerParamForm::setSpecs(const std::vector<ParamSpec>& specs) {
  while (form_->rowCount() > 0) form_->removeRow(0);
  editors_.clear();
  specs_ = specs;
  for (const ParamSpec& spec : specs_) {
    QWidget* editor = nullptr;
    switch (spec.type) {
      case ParamSpec::Type::Int: {
        auto* box = new QSpinBox(this);
        box->setRange(clampInt(spec.min), clampInt(spec.max));
        connect(box, &QSpinBox::valueChanged, this, &PlannerParamForm::changed);
        editor = box;
        break;
      }
      case ParamSpec::Type::Double: {
        auto* box = new QDoubleSpinBox(this);
        box->setDecimals(4);
        box->setRange(spec.min, spec.max);
        box->setSingleStep(std::max(1e-4, (spec.max - spec.min) / 100.0));
        connect(box, &QDoubleSpinBox::valueChanged, this, &PlannerParamForm::changed);
        editor = box;
        break;
      }
      case ParamSpec::Type::Bool: {
        auto* box = new QCheckBox(this);
        connect(box, &QCheckBox::toggled, this, &PlannerParamForm::changed);
        editor = box;
        break;
      }
      case ParamSpec::Type::Choice: {
        auto* box = new QComboBox(this);
        for (const std::string& c : spec.choices) box->addItem(QString::fromStdString(c));
        connect(box, &QComboBox::currentIndexChanged, this, &PlannerParamForm::changed);
        editor = box;
        break;
      }
    }
    editor->setObjectName(QString::fromStdString("param_" + spec.name));
    editor->setToolTip(QString::fromStdString(spec.help));
    auto* label = new QLabel(labelFor(spec.name), this);
    label->setToolTip(QString::fromStdString(spec.help));
    form_->addRow(label, editor);
    editors_.push_back(editor);
  }
  resetToDefaults();
}

std::map<std::string, std::string> PlannerParamForm::values() const {
  std::map<std::string, std::string> out;
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    QWidget* e = editors_[i];
    std::string text;
    if (auto* s = qobject_cast<QSpinBox*>(e))
      text = std::to_string(s->value());
    else if (auto* d = qobject_cast<QDoubleSpinBox*>(e))
      text = QString::number(d->value(), 'g', 10).toStdString();
    else if (auto* c = qobject_cast<QCheckBox*>(e))
      text = c->isChecked() ? "true" : "false";
    else if (auto* b = qobject_cast<QComboBox*>(e))
      text = b->currentText().toStdString();
    out[specs_[i].name] = text;
  }
  return out;
}

void PlannerParamForm::setValues(const std::map<std::string, std::string>& values) {
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const auto it = values.find(specs_[i].name);
    if (it == values.end()) continue;
    const QString text = QString::fromStdString(it->second);
    QWidget* e = editors_[i];
    bool ok = false;
    if (auto* s = qobject_cast<QSpinBox*>(e)) {
      const double v = QLocale::c().toDouble(text, &ok);
      if (ok) s->setValue(clampInt(std::round(v)));
    } else if (auto* d = qobject_cast<QDoubleSpinBox*>(e)) {
      const double v = QLocale::c().toDouble(text, &ok);
      if (ok) d->setValue(v);
    } else if (auto* c = qobject_cast<QCheckBox*>(e)) {
      c->setChecked(text == QLatin1String("true") || text == QLatin1String("1"));
    } else if (auto* b = qobject_cast<QComboBox*>(e)) {
      const int idx = b->findText(text);
      if (idx >= 0) b->setCurrentIndex(idx);
    }
  }
}

void PlannerParamForm::resetToDefaults() {
  std::map<std::string, std::string> defaults;
  for (const ParamSpec& s : specs_) defaults[s.name] = s.default_value;
  setValues(defaults);
}

QWidget* PlannerParamForm::editorFor(const std::string& name) const {
  for (std::size_t i = 0; i < specs_.size(); ++i)
    if (specs_[i].name == name) return editors_[i];
  return nullptr;
}

}  // namespace pdm::gui
