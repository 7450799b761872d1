// SPDX-License-Identifier: GPL-3.0-or-later
#include "battery_page.h"

#include <algorithm>

#include <QDoubleSpinBox>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include "battery_fit_runner.h"
#include "battery_plots.h"
#include "io/atomic_file_write.h"
#include "io/battery_cell_file.h"
#include "io/capacity_history_reader.h"
#include "io/discharge_csv_reader.h"
#include "model/battery_param_names.h"
#include "pack_health_panel.h"
#include "time_series_plot.h"

namespace pdm::station {
namespace {

QPushButton* addButton(QWidget* owner, QBoxLayout* row, const QString& label, const QString& tip) {
  auto* b = new QPushButton(label, owner);
  b->setToolTip(tip);
  row->addWidget(b);
  return b;
}

double fittedValue(const CellFitResult& r, const std::string& name) {
  if (name == kInitialSocName) return r.cell.initial_soc;
  return r.cell.params.*findBatteryParam(name)->member;
}

}  // namespace

BatteryPage::BatteryPage(Document* doc, QWidget* parent)
    : QWidget(parent), doc_(doc), runner_(std::make_unique<BatteryFitRunner>()) {
  auto* split = new QSplitter(Qt::Horizontal, this);
  auto* scroll = new QScrollArea(split);
  scroll->setWidget(buildControls());
  scroll->setWidgetResizable(true);
  // Narrow enough that the main window, docks beside it, still fits 1400 px (a QTabWidget is as wide as its
  // widest page); the splitter gives the controls their natural width when there is room.
  scroll->setMinimumWidth(300);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  auto* plots = new QWidget(split);
  auto* plot_layout = new QVBoxLayout(plots);
  voltage_plot_ = new gui::TimeSeriesPlot(plots);
  voltage_plot_->setObjectName("batteryVoltagePlot");
  voltage_plot_->setTitle(tr("Measured (points) against fitted (lines)"));
  voltage_plot_->setAxisLabels(tr("time since the load began (s)"), tr("terminal voltage (V)"));
  residual_plot_ = new gui::TimeSeriesPlot(plots);
  residual_plot_->setObjectName("batteryResidualPlot");
  residual_plot_->setTitle(tr("Residuals, fitted minus measured"));
  residual_plot_->setAxisLabels(tr("time since the load began (s)"), tr("residual (mV)"));
  fade_plot_ = new gui::TimeSeriesPlot(plots);
  fade_plot_->setObjectName("batteryFadePlot");
  fade_plot_->setTitle(tr("Capacity history and the aging forecast"));
  fade_plot_->setAxisLabels(tr("cycle"), tr("capacity (Ah)"));
  plot_layout->addWidget(voltage_plot_, 3);
  plot_layout->addWidget(residual_plot_, 2);
  plot_layout->addWidget(fade_plot_, 3);
  split->setStretchFactor(1, 1);
  split->setSizes({480, 920});
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(split);

  connect(runner_.get(), &BatteryFitRunner::progress, this, [this](int it, double rmse, long sims) {
    progress_->setFormat(tr("iteration %1: %2 mV, %3 simulations").arg(it).arg(rmse, 0, 'f', 2).arg(sims));
  });
  connect(runner_.get(), &BatteryFitRunner::finished, this, &BatteryPage::onFitDone);
  connect(runner_.get(), &BatteryFitRunner::failed, this, [this](const QString& m) {
    fit_button_->setEnabled(true);
    cancel_button_->setEnabled(false);
    progress_->setRange(0, 1);
    progress_->setFormat(tr("not fitted"));
    emit message(tr("Fit: %1").arg(m));
    emit fitFinished();
  });
}

BatteryPage::~BatteryPage() = default;

QGroupBox* BatteryPage::buildAgingGroup(QWidget* panel) {
  auto* aging = new QGroupBox(tr("Aging"), panel);
  auto* a = new QFormLayout(aging);
  history_label_ = new QLabel(tr("no history"), aging);
  history_label_->setWordWrap(true);
  auto* load_history = new QPushButton(tr("Load history…"), aging);
  connect(load_history, &QPushButton::clicked, this, [this] { loadHistory(); });
  a->addRow(load_history, history_label_);
  train_ = new QSpinBox(aging);
  train_->setRange(3, 100000);
  train_->setValue(60);
  connect(train_, &QSpinBox::editingFinished, this, [this] { train_chosen_ = true; });
  a->addRow(tr("Train on the first"), train_);
  eol_ = new QDoubleSpinBox(aging);
  eol_->setRange(0.001, 1000.0);
  eol_->setDecimals(3);
  eol_->setValue(1.4);
  eol_->setSuffix(" Ah");
  a->addRow(tr("End of life below"), eol_);
  auto* forecast = new QPushButton(tr("Forecast"), aging);
  connect(forecast, &QPushButton::clicked, this, [this] { runForecast(); });
  forecast_label_ = new QLabel(aging);
  forecast_label_->setWordWrap(true);
  a->addRow(forecast, forecast_label_);
  return aging;
}

QWidget* BatteryPage::buildControls() {
  auto* panel = new QWidget;
  auto* col = new QVBoxLayout(panel);

  auto* measured = new QGroupBox(tr("Measured discharges"), panel);
  auto* m = new QVBoxLayout(measured);
  files_ = new QListWidget(measured);
  files_->setObjectName("dischargeFiles");
  files_->setMaximumHeight(90);
  m->addWidget(files_);
  auto* row = new QHBoxLayout;
  connect(addButton(panel, row, tr("Load…"), tr("CSV files of one discharge each (docs/battery.md)")),
          &QPushButton::clicked, this, [this] { loadDischarges(); });
  connect(addButton(panel, row, tr("Clear"), tr("Forget the loaded discharges")), &QPushButton::clicked, this,
          [this] {
            discharges_.clear();
            files_->clear();
          });
  fit_button_ = addButton(panel, row, tr("Fit"), tr("Identify the cell from the discharges, jointly"));
  cancel_button_ = addButton(panel, row, tr("Cancel"), tr("Stop the fit; the best point so far is kept"));
  cancel_button_->setEnabled(false);
  connect(fit_button_, &QPushButton::clicked, this, [this] { startFit(); });
  connect(cancel_button_, &QPushButton::clicked, this, &BatteryPage::cancelFit);
  m->addLayout(row);
  progress_ = new QProgressBar(measured);
  progress_->setRange(0, 1);
  progress_->setTextVisible(true);
  progress_->setFormat(tr("not fitted"));
  m->addWidget(progress_);
  fit_summary_ = new QLabel(measured);
  fit_summary_->setWordWrap(true);
  m->addWidget(fit_summary_);
  results_ = new QTableWidget(0, 4, measured);
  results_->setObjectName("fitResults");
  results_->setHorizontalHeaderLabels({tr("Name"), tr("Value"), tr("Std error"), tr("Unit")});
  results_->verticalHeader()->setVisible(false);
  results_->horizontalHeader()->setStretchLastSection(true);
  results_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  results_->setMinimumHeight(200);
  m->addWidget(results_);
  auto* save_row = new QHBoxLayout;
  connect(addButton(panel, save_row, tr("Save cell…"),
                    tr("Write the fitted cell (the file pdm battery --params reads)")),
          &QPushButton::clicked, this, [this] { saveCell(); });
  save_row->addStretch(1);
  m->addLayout(save_row);
  col->addWidget(measured);

  col->addWidget(buildAgingGroup(panel));

  health_ = new PackHealthPanel(doc_, panel);
  connect(health_, &PackHealthPanel::message, this, &BatteryPage::message);
  connect(health_, &PackHealthPanel::fillRequested, this, [this](PackHealthPanel::Source source) {
    if (source == PackHealthPanel::Source::Forecast)
      healthFromForecast();
    else
      healthFromFit();
  });
  col->addWidget(health_);
  col->addStretch(1);
  return panel;
}

bool BatteryPage::loadDischarges(const QStringList& given) {
  QStringList paths = given;
  if (paths.isEmpty() && interactive_)
    paths =
        QFileDialog::getOpenFileNames(this, tr("Measured discharges"), {}, tr("CSV (*.csv);;All files (*)"));
  if (paths.isEmpty()) return false;
  for (const QString& p : paths) {
    DischargeReadResult r = readDischargeCsv(p.toStdString());
    if (!r.discharge) {
      emit message(QString::fromStdString(r.error));
      return false;
    }
    files_->addItem(tr("%1 (%2 rows under load)").arg(QFileInfo(p).fileName()).arg(r.discharge->size()));
    discharges_.push_back(std::move(*r.discharge));
  }
  emit message(tr("%1 discharges loaded").arg(discharges_.size()));
  return true;
}

bool BatteryPage::startFit() {
  if (discharges_.empty()) {
    emit message(tr("Load a measured discharge first"));
    return false;
  }
  if (!runner_->start(discharges_, {})) return false;
  fit_button_->setEnabled(false);
  cancel_button_->setEnabled(true);
  progress_->setRange(0, 0);  // busy
  progress_->setFormat(tr("fitting…"));
  return true;
}

void BatteryPage::cancelFit() {
  runner_->cancel();
}

bool BatteryPage::fitNow() {
  if (!startFit()) return false;
  QEventLoop loop;
  connect(this, &BatteryPage::fitFinished, &loop, &QEventLoop::quit);
  loop.exec();
  return fit_ != nullptr;
}

void BatteryPage::onFitDone() {
  fit_ = runner_->lastResult();
  fit_button_->setEnabled(true);
  cancel_button_->setEnabled(false);
  progress_->setRange(0, 1);
  progress_->setValue(1);
  progress_->setFormat(fit_->stopped     ? tr("stopped: the best point so far")
                       : fit_->converged ? tr("converged")
                                         : tr("not converged"));
  showFit();
  emit message(tr("Fitted: %1 mV over %2 files, %3 simulations, %4 s")
                   .arg(fit_->rmse_mv, 0, 'f', 2)
                   .arg(fit_->files.size())
                   .arg(fit_->evaluations)
                   .arg(fit_->wall_s, 0, 'f', 1));
  emit fitFinished();
}

void BatteryPage::showFit() {
  const CellFitResult& r = *fit_;
  results_->setRowCount(static_cast<int>(r.names.size()));
  for (int i = 0; i < static_cast<int>(r.names.size()); ++i) {
    const std::string& n = r.names[static_cast<std::size_t>(i)];
    const double se = r.std_errors[static_cast<std::size_t>(i)];
    const BatteryParamName* entry = findBatteryParam(n);
    results_->setItem(i, 0, new QTableWidgetItem(QString::fromStdString(n)));
    results_->setItem(i, 1, new QTableWidgetItem(QString::number(fittedValue(r, n), 'g', 6)));
    results_->setItem(i, 2,
                      new QTableWidgetItem(std::isfinite(se) ? QString::number(se, 'g', 3) : tr("n/a")));
    results_->setItem(
        i, 3,
        new QTableWidgetItem(
            entry ? QString::fromUtf8(entry->unit.data(), static_cast<int>(entry->unit.size())) : "-"));
  }
  fit_summary_->setText(tr("RMSE %1 mV, %2 iterations, %3 simulations, %4 s. Ta %5 C.")
                            .arg(r.rmse_mv, 0, 'f', 2)
                            .arg(r.iterations)
                            .arg(r.evaluations)
                            .arg(r.wall_s, 0, 'f', 2)
                            .arg(r.cell.params.Ta - 273.15, 0, 'f', 1));
  std::vector<double> leads;
  for (const MeasuredDischarge& d : discharges_) leads.push_back(d.load_lead_s);
  gui::plotFitCurves(*voltage_plot_, residual_plot_, r, leads);
}

bool BatteryPage::saveCell(const QString& given) {
  if (!fit_) {
    emit message(tr("Fit a cell first"));
    return false;
  }
  QString path = given;
  if (path.isEmpty() && interactive_)
    path = QFileDialog::getSaveFileName(this, tr("Save cell"), {}, tr("Cell (*.json)"));
  if (path.isEmpty()) return false;
  if (auto failure = writeFileAtomically(writeBatteryCellText(fit_->cell), path.toStdString())) {
    emit message(tr("Cell not saved: %1").arg(QString::fromStdString(failure->message)));
    return false;
  }
  emit message(tr("Cell saved to %1 (the Vehicle tab's Use cell file flies it)").arg(path));
  emit cellSaved(path);
  return true;
}

bool BatteryPage::loadHistory(const QString& given) {
  QString path = given;
  if (path.isEmpty() && interactive_)
    path = QFileDialog::getOpenFileName(this, tr("Capacity history"), {}, tr("CSV (*.csv);;All files (*)"));
  if (path.isEmpty()) return false;
  CapacityHistoryRead r = readCapacityHistoryCsv(path.toStdString());
  if (!r.history) {
    emit message(QString::fromStdString(r.error));
    return false;
  }
  history_ = std::move(r.history);
  history_label_->setText(tr("%1: %2 cycles, %3 to %4 Ah")
                              .arg(QFileInfo(path).fileName())
                              .arg(history_->size())
                              .arg(history_->capacity_ah.front(), 0, 'f', 3)
                              .arg(history_->capacity_ah.back(), 0, 'f', 3));
  train_->setMaximum(static_cast<int>(history_->size()));  // clamps a larger choice to every row
  if (!train_chosen_)
    train_->setValue(static_cast<int>(history_->size()));  // a pack's forecast uses all it knows
  health_->setPackCycle(history_->cycle.back());
  return runForecast();
}

bool BatteryPage::runForecast() {
  if (!history_) {
    emit message(tr("Load a capacity history first"));
    return false;
  }
  AgingOptions o;
  o.train = std::min(train_->value(), static_cast<int>(history_->size()));
  o.eol_ah = eol_->value();
  try {
    forecast_ = forecastAging(*history_, o);
  } catch (const std::invalid_argument& e) {
    emit message(QString::fromStdString(e.what()));
    return false;
  }
  showForecast();
  return true;
}

void BatteryPage::showForecast() {
  const AgingForecast& f = *forecast_;
  auto cycle = [](const std::optional<int>& c) {
    return c ? QString::number(*c) : tr("beyond %1").arg("horizon");
  };
  forecast_label_->setText(
      tr("End of life (below %1 Ah): cycle %2 (5 %: %3, 95 %: %4). Fade now %5 mAh/cycle; "
         "%6 rests seen.")
          .arg(f.eol_ah)
          .arg(cycle(f.eol_p50), cycle(f.eol_p5), cycle(f.eol_p95))
          .arg(1000.0 * f.fade_rate_p50_ah, 0, 'f', 2)
          .arg(f.rest_cycles.size()));
  gui::plotFadeForecast(*fade_plot_, *history_, f);
}

void BatteryPage::setTrainCycles(int cycles) {
  train_->setValue(cycles);
  train_chosen_ = true;
}

double BatteryPage::capacityFraction() const {
  return health_->capacityFraction();
}
double BatteryPage::resistanceFactor() const {
  return health_->resistanceFactor();
}

void BatteryPage::setHealthFields(double capacity_fraction, double resistance_factor) {
  health_->setFields(capacity_fraction, resistance_factor);
}

bool BatteryPage::healthFromForecast() {
  if (!forecast_) {
    emit message(tr("Forecast an aging history first"));
    return false;
  }
  // Measured where the history has the cycle, the forecast's median past its end; over the first cycle's.
  const int c = health_->packCycle();
  double capacity = capacityAt(*history_, c);
  if (c > history_->cycle.back()) {
    const auto band = std::find_if(forecast_->predicted.begin(), forecast_->predicted.end(),
                                   [c](const CycleBand& b) { return b.cycle == c; });
    if (band == forecast_->predicted.end()) {
      emit message(tr("Cycle %1 is past the forecast's horizon (%2)").arg(c).arg(forecast_->horizon_cycle));
      return false;
    }
    capacity = band->p50;
  }
  health_->setCapacityFraction(capacity / history_->capacity_ah.front());
  emit message(tr("Capacity at cycle %1: %2 Ah, %3 of the first cycle's")
                   .arg(c)
                   .arg(capacity, 0, 'f', 3)
                   .arg(health_->capacityFraction(), 0, 'f', 3));
  return true;
}

bool BatteryPage::healthFromFit() {
  const VehicleParams& v = doc_->scenario().vehicle;
  if (!fit_ || !v.fittedCell()) {
    emit message(tr("Needs a fit and a vehicle that flies a fitted cell (Vehicle tab: Use cell file)"));
    return false;
  }
  const BatteryParams& now = fit_->cell.params;
  health_->setFields(now.qMax / v.cell.qMax, (now.Rs + now.Rcp0) / (v.cell.Rs + v.cell.Rcp0));
  return true;
}

bool BatteryPage::applyHealth() {
  return health_->apply();
}

bool BatteryPage::clearHealth() {
  return health_->clear();
}

}  // namespace pdm::station
