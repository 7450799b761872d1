// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A form built from a planner's declared parameters (ParamSpec): a spin box per Int or Double with its
// range, a check box per Bool, a combo box per Choice, each with the declaration's help as tooltip. Knows
// nothing about any particular planner. GUI thread only.
#include <QWidget>
#include <map>
#include <string>
#include <vector>

#include "planning/planner_params.h"

class QFormLayout;

namespace pdm::gui {

class PlannerParamForm : public QWidget {
  Q_OBJECT

 public:
  explicit PlannerParamForm(QWidget* parent = nullptr);

  void setSpecs(const std::vector<ParamSpec>& specs);
  [[nodiscard]] const std::vector<ParamSpec>& specs() const { return specs_; }
  // Current values as text, one per declared parameter.
  [[nodiscard]] std::map<std::string, std::string> values() const;
  // Sets the named values (unknown names and unparsable text are ignored).
  void setValues(const std::map<std::string, std::string>& values);
  void resetToDefaults();
  [[nodiscard]] QWidget* editorFor(const std::string& name) const;

 signals:
  void changed();

 private:
  std::vector<ParamSpec> specs_;
  std::vector<QWidget*> editors_;
  QFormLayout* form_;
};

}  // namespace pdm::gui
