// SPDX-License-Identifier: GPL-3.0-or-later
#include "planner_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>

#include "io/number_text.h"
#include "planner_param_form.h"

namespace pdm::gui {
namespace {

// "4 → 8 → 1"
QString routeText(const std::vector<int>& route) {
  return QString::fromStdString(idListText(route, " → "));
}

// A finished search is often faster than the running display's tenths: milliseconds then.
QString seconds(double t_s) {
  return t_s < 1.0 ? QStringLiteral("%1 ms").arg(1000.0 * t_s, 0, 'f', 0)
                   : QStringLiteral("%1 s").arg(t_s, 0, 'f', 1);
}

}  // namespace

PlannerPanel::PlannerPanel(QWidget* parent) : QWidget(parent) {
  context_ = new QLabel(this);
  context_->setObjectName("contextLabel");
  context_->setWordWrap(true);
  context_->setStyleSheet("font-weight: bold;");
  planner_ = new QComboBox(this);
  planner_->setObjectName("plannerCombo");
  planner_->setToolTip(tr("The planning algorithm"));
  // The longest title must not widen the dock (and the window past 1400 px): the list shows titles whole.
  planner_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  planner_->setMinimumContentsLength(32);
  description_ = new QLabel(this);
  description_->setWordWrap(true);
  description_->setStyleSheet("color: #555;");
  form_ = new PlannerParamForm(this);

  time_limit_ = new QDoubleSpinBox(this);
  time_limit_->setObjectName("timeLimit");
  time_limit_->setRange(0.0, 86400.0);
  time_limit_->setDecimals(1);
  time_limit_->setSuffix(tr(" s"));
  time_limit_->setSpecialValueText(tr("none"));
  time_limit_->setValue(120.0);
  time_limit_->setToolTip(tr("Stop after this much wall time and keep the best route so far (0: no limit)"));
  max_calls_ = new QSpinBox(this);
  max_calls_->setObjectName("maxCalls");
  max_calls_->setRange(0, 100000000);
  max_calls_->setSpecialValueText(tr("none"));
  max_calls_->setToolTip(tr("Stop after this many simulator calls (0: no limit)"));

  risk_aware_ = new QCheckBox(tr("Risk-aware"), this);
  risk_aware_->setObjectName("riskAware");
  risk_aware_->setToolTip(
      tr("Plan on samples of the mission's uncertainty: the route may fail on at most the "
         "risk's share of them (needs an uncertainty preset)"));
  risk_ = new QDoubleSpinBox(this);
  risk_->setObjectName("risk");
  risk_->setRange(0.001, 0.5);
  risk_->setDecimals(3);
  risk_->setSingleStep(0.01);
  risk_->setValue(0.05);
  risk_->setToolTip(tr("The allowed probability of failure"));
  risk_samples_ = new QSpinBox(this);
  risk_samples_->setObjectName("riskSamples");
  risk_samples_->setRange(10, 2000);
  risk_samples_->setValue(100);
  risk_samples_->setToolTip(tr("K, the planning samples (each route is flown on every one of them)"));
  connect(risk_aware_, &QCheckBox::toggled, this, [this] { setRunning(running_); });

  run_ = new QPushButton(tr("Run"), this);
  run_->setObjectName("runButton");
  run_->setToolTip(tr("Replan from the fault with the chosen planner (Ctrl+R)"));
  run_->setDefault(true);
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setObjectName("cancelButton");
  cancel_->setToolTip(tr("Stop the search; the best route found so far is kept (Esc)"));
  progress_ = new QProgressBar(this);
  progress_->setObjectName("planProgress");
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  progress_->setTextVisible(false);

  calls_ = new QLabel("-", this);
  calls_->setObjectName("callsLabel");
  legs_ = new QLabel("-", this);
  legs_->setObjectName("legsLabel");
  best_ = new QLabel("-", this);
  best_->setObjectName("bestLabel");
  best_->setWordWrap(true);
  elapsed_ = new QLabel("-", this);
  elapsed_->setObjectName("elapsedLabel");
  status_ = new QLabel(this);
  status_->setObjectName("statusLabel");
  status_->setWordWrap(true);

  auto* params_box = new QGroupBox(tr("Parameters"), this);
  auto* params_layout = new QVBoxLayout(params_box);
  // A planner with many parameters (exact has eight) scrolls in the space the dock gives it, instead of
  // squeezing its rows over each other.
  form_scroll_ = new QScrollArea(params_box);
  form_scroll_->setWidget(form_);
  form_scroll_->setWidgetResizable(true);
  form_scroll_->setFrameShape(QFrame::NoFrame);
  form_scroll_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  params_layout->addWidget(form_scroll_, 1);
  auto* limits = new QFormLayout;
  limits->addRow(tr("Time limit"), time_limit_);
  limits->addRow(tr("Max simulator calls"), max_calls_);
  limits->addRow(risk_aware_);
  limits->addRow(tr("Risk"), risk_);
  limits->addRow(tr("Planning samples"), risk_samples_);
  params_layout->addLayout(limits);

  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  auto* stats = new QGridLayout;
  stats->addWidget(new QLabel(tr("Simulator calls"), this), 0, 0);
  stats->addWidget(calls_, 0, 1);
  stats->addWidget(new QLabel(tr("Legs integrated"), this), 1, 0);
  stats->addWidget(legs_, 1, 1);
  stats->addWidget(new QLabel(tr("Elapsed"), this), 2, 0);
  stats->addWidget(elapsed_, 2, 1);
  stats->addWidget(new QLabel(tr("Best"), this), 3, 0, Qt::AlignTop);
  stats->addWidget(best_, 3, 1);
  stats->setColumnStretch(1, 1);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(context_);
  layout->addWidget(planner_);
  layout->addWidget(description_);
  layout->addWidget(params_box);
  layout->addLayout(buttons);
  layout->addWidget(progress_);
  layout->addLayout(stats);
  layout->addWidget(status_);
  layout->addStretch(1);

  tick_.setInterval(kTickMs);
  connect(&tick_, &QTimer::timeout, this, &PlannerPanel::tick);
  clock_ = [this] { return run_timer_.isValid() ? run_timer_.elapsed() : qint64{0}; };

  connect(planner_, &QComboBox::currentIndexChanged, this, &PlannerPanel::onPlannerChosen);
  connect(run_, &QPushButton::clicked, this, &PlannerPanel::requestRun);
  connect(cancel_, &QPushButton::clicked, this, &PlannerPanel::cancelRequested);
  setRunning(false);
}

void PlannerPanel::setPlanners(const PlannerRegistry& registry) {
  const QString keep = currentPlanner();
  planners_.clear();
  for (const PlannerInfo& p : registry.planners())
    planners_.push_back({QString::fromStdString(p.name), QString::fromStdString(p.title),
                         QString::fromStdString(p.description), p.params, p.exact, p.anytime,
                         p.deterministic});
  {
    const QSignalBlocker block(planner_);
    planner_->clear();
    for (const Entry& e : planners_)
      planner_->addItem(QStringLiteral("%1 — %2").arg(e.name, e.title), e.name);
  }
  const QString wanted = keep.isEmpty() ? QString::fromStdString(registry.default_planner) : keep;
  const int idx = planner_->findData(wanted);
  planner_->setCurrentIndex(-1);
  planner_->setCurrentIndex(idx >= 0 ? idx : 0);
  setRunning(running_);
}

QStringList PlannerPanel::plannerNames() const {
  QStringList names;
  for (const Entry& e : planners_) names << e.name;
  return names;
}

void PlannerPanel::setCurrentPlanner(const QString& name) {
  const int idx = planner_->findData(name);
  if (idx >= 0) planner_->setCurrentIndex(idx);
}

QString PlannerPanel::currentPlanner() const {
  return planner_->currentData().toString();
}

PlanRequest PlannerPanel::request() const {
  PlanRequest r;
  r.planner = currentPlanner().toStdString();
  r.params = form_->values();
  r.time_limit_s = time_limit_->value();
  r.max_calls = max_calls_->value();
  if (uncertainty_ && risk_aware_->isChecked()) {
    r.risk = risk_->value();
    r.risk_samples = risk_samples_->value();
  }
  return r;
}

bool PlannerPanel::riskAware() const {
  return uncertainty_ && risk_aware_->isChecked();
}

void PlannerPanel::tick() {
  if (running_) elapsed_->setText(QStringLiteral("%1 s").arg(clock_() / 1000.0, 0, 'f', 1));
}

void PlannerPanel::setRunning(bool running) {
  if (running && !running_) {
    run_timer_.start();
    clock_ran_ = true;
    tick_.start();
  } else if (!running) {
    tick_.stop();
  }
  running_ = running;
  run_->setEnabled(!running && !planners_.empty());
  cancel_->setEnabled(running);
  planner_->setEnabled(!running);
  form_->setEnabled(!running);
  time_limit_->setEnabled(!running);
  max_calls_->setEnabled(!running);
  risk_aware_->setEnabled(!running && uncertainty_);
  risk_->setEnabled(!running && uncertainty_ && risk_aware_->isChecked());
  risk_samples_->setEnabled(!running && uncertainty_ && risk_aware_->isChecked());
  if (running) {
    progress_->setRange(0, 0);  // busy until a report gives a fraction
    calls_->setText("0");
    legs_->setText("0");
    elapsed_->setText("0.0 s");
    best_->setText("-");
    status_->setText(tr("Planning..."));
  } else if (progress_->maximum() == 0) {
    progress_->setRange(0, 1000);
    progress_->setValue(0);
  }
}

void PlannerPanel::setBeforeTakeOff(bool before_take_off) {
  context_->setText(before_take_off ? tr("Planning before take-off: no fault, the whole mission from home")
                                    : tr("Replanning after the fault: the rest of the mission"));
  run_->setToolTip(before_take_off
                       ? tr("Plan the whole mission before take-off with the chosen planner (Ctrl+R)")
                       : tr("Replan from the fault with the chosen planner (Ctrl+R)"));
}

void PlannerPanel::setUncertainty(bool available, double risk, int samples, bool risk_aware_default,
                                  bool reset) {
  // The mission's defaults when uncertainty appears or goes, its default changes (a preset sets the mode) or
  // another mission is opened; afterwards the operator's values stay.
  if (reset || available != uncertainty_ || risk_aware_default != risk_default_) {
    if (available) {
      risk_->setValue(risk);
      risk_samples_->setValue(std::min(samples, risk_samples_->maximum()));
    }
    // A stochastic mission plans risk-aware by default (docs/formats.md); a deterministic one does not.
    const QSignalBlocker block(risk_aware_);
    risk_aware_->setChecked(available && risk_aware_default);
  }
  risk_default_ = risk_aware_default;
  uncertainty_ = available;
  risk_aware_->setToolTip(available
                              ? tr("Plan on samples of the mission's uncertainty: the route may fail on "
                                   "at most the risk's share of them")
                              : tr("The mission has no uncertainty: choose a preset in the Uncertainty "
                                   "panel to plan risk-aware"));
  setRunning(running_);
}

void PlannerPanel::clearResult() {
  clock_ran_ = false;
  for (QLabel* l : {calls_, legs_, elapsed_, best_}) l->setText("-");
  progress_->setRange(0, 1000);
  progress_->setValue(0);
}

void PlannerPanel::showProgress(const pdm::ProgressReport& p) {
  calls_->setText(QLocale().toString(static_cast<qlonglong>(p.calls)));
  legs_->setText(QLocale().toString(static_cast<qlonglong>(p.legs)));
  // While running the panel's own clock: the reports after the search (the predictions) carry no time.
  if (running_)
    tick();
  else
    elapsed_->setText(QStringLiteral("%1 s").arg(p.elapsed_s, 0, 'f', 1));
  best_->setText(p.has_solution
                     ? tr("reward %1: %2").arg(p.best_reward, 0, 'g', 6).arg(routeText(p.best_route))
                     : tr("no route home yet"));
  if (p.fraction >= 0.0) {
    progress_->setRange(0, 1000);
    progress_->setValue(static_cast<int>(p.fraction * 1000.0));
  }
}

void PlannerPanel::showResult(const pdm::PlanResult& r) {
  progress_->setRange(0, 1000);
  progress_->setValue(r.status == PlanStatus::Stopped ? progress_->value() : 1000);
  calls_->setText(QLocale().toString(static_cast<qlonglong>(r.counters.calls)));
  legs_->setText(QLocale().toString(static_cast<qlonglong>(r.counters.legs)));
  // The run as the panel timed it (the search, then the predictions of the candidates), and the search's own
  // time when they differ; a plan on the calling thread has only the search's.
  const double total_s = clock_ran_ ? clock_() / 1000.0 : 0.0;
  elapsed_->setText(clock_ran_ && total_s >= r.wall_s + 0.05
                        ? tr("%1 (search %2)").arg(seconds(total_s), seconds(r.wall_s))
                        : seconds(r.wall_s));
  clock_ran_ = false;
  best_->setText(r.has_solution
                     ? tr("reward %1: %2").arg(r.best_reward, 0, 'g', 6).arg(routeText(r.best_route))
                     : tr("no route gets home"));
  status_->setText(
      tr("%1: %2, %3 candidates")
          .arg(QString::fromStdString(r.planner), QString::fromUtf8(planStatusName(r.status).data()))
          .arg(r.candidates.size()));
}

void PlannerPanel::showMessage(const QString& text) {
  status_->setText(text);
}

void PlannerPanel::requestRun() {
  if (running_ || planners_.empty()) return;
  emit runRequested(request());
}

void PlannerPanel::onPlannerChosen(int index) {
  if (index < 0 || index >= static_cast<int>(planners_.size())) return;
  const Entry& e = planners_[static_cast<std::size_t>(index)];
  QString caps;
  if (e.exact) caps += tr("exact");
  if (e.anytime) caps += (caps.isEmpty() ? "" : ", ") + tr("anytime");
  if (!e.deterministic) caps += (caps.isEmpty() ? "" : ", ") + tr("stochastic");
  description_->setText(e.description + (caps.isEmpty() ? QString() : QStringLiteral(" (") + caps + ")"));
  planner_->setToolTip(e.description);
  form_->setSpecs(e.params);
  form_scroll_->setVisible(!e.params.empty());
}

}  // namespace pdm::gui
