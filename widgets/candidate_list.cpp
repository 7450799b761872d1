// SPDX-License-Identifier: GPL-3.0-or-later
#include "candidate_list.h"

#include <QHeaderView>
#include <QPixmap>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "failure_text.h"
#include "io/number_text.h"
#include "ranking_note.h"
#include "route_palette.h"

namespace pdm::gui {
namespace {

constexpr int kHeaderPadding_px = 14;  // the header's margins around its text

enum Column {
  kRoute,
  kReward,
  kMargin,
  kOutcome,
  kEnergy,
  kHealth,
  kMotorTemp,
  kDuration,
  kNoReturn,
  kPFail,
  kPFailUpper,
  kColumns
};

// "4 → 8 → 1"
QString routeText(const std::vector<int>& route) {
  return QString::fromStdString(idListText(route, " → "));
}

QTableWidgetItem* number(double v, int decimals) {
  auto* item = new QTableWidgetItem(QString::number(v, 'f', decimals));
  item->setData(Qt::UserRole, v);
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

QIcon swatch(const QColor& c) {
  QPixmap pm(14, 14);
  pm.fill(c);
  return QIcon(pm);
}

}  // namespace

CandidateList::CandidateList(QWidget* parent) : QWidget(parent), table_(new QTableWidget(this)) {
  table_->setObjectName("candidateTable");
  table_->setColumnCount(kColumns);
  table_->setHorizontalHeaderLabels({tr("Route after the fault"), tr("Reward"), tr("Margin"), tr("Outcome"),
                                     tr("Energy end"), tr("Health end"), tr("Max motor °C"),
                                     tr("Duration (s)"), tr("No return (s)"), tr("P(fail)"),
                                     tr("P(fail) ≤")});
  setBeforeTakeOff(false);
  table_->horizontalHeaderItem(kMargin)->setToolTip(
      tr("Safety margin: the lowest min(h_e, h_h) over the flight after the fault (from take-off for the "
         "initial route), as pdm simulate --json reports it; under risk-aware planning, over the planning "
         "samples that get home. Routes of equal reward are ranked by it (the larger first); hover a route "
         "for why it stands where it does"));
  table_->horizontalHeaderItem(kEnergy)->setToolTip(tr("Energy index h_e at landing (or failure)"));
  table_->horizontalHeaderItem(kHealth)->setToolTip(tr("Health index h_h at landing (or failure)"));
  table_->horizontalHeaderItem(kNoReturn)->setToolTip(
      tr("Point of no return: the last mission time after the fault (to about 1 s) from which a direct "
         "return home is still predicted to get there; 'always': from every point of the flight, 'never': "
         "from none. The map marks it on the route's track"));
  table_->horizontalHeaderItem(kPFail)->setToolTip(
      tr("Probability of failure under the mission's uncertainty: the share of Monte-Carlo flights (the "
         "evaluation samples, independent of the planner's) that fail"));
  table_->horizontalHeaderItem(kPFailUpper)->setToolTip(
      tr("One-sided 95 % Clopper-Pearson upper bound on the probability of failure"));
  setUncertaintyColumnsVisible(false);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->setDefaultSectionSize(22);
  // The route takes what the figures leave; their headers wrap at spaces ("Max motor / °C") so that the
  // columns are as wide as their numbers, not their one-line titles, and the route stays readable beside
  // eleven columns in a 900-pixel dock.
  table_->horizontalHeader()->setSectionResizeMode(kRoute, QHeaderView::Stretch);
  for (int c = kReward; c < kColumns; ++c)
    table_->horizontalHeader()->setSectionResizeMode(c, QHeaderView::Interactive);
  table_->horizontalHeader()->setDefaultAlignment(Qt::AlignCenter |
                                                  static_cast<Qt::Alignment>(Qt::TextWordWrap));
  // The header's height is its first row of text otherwise: room for the second line of a wrapped title.
  table_->horizontalHeader()->setMinimumHeight(2 * table_->horizontalHeader()->fontMetrics().lineSpacing() +
                                               8);
  fit_timer_.setSingleShot(true);
  connect(&fit_timer_, &QTimer::timeout, this, &CandidateList::fitColumns);
  fitColumns();
  table_->setToolTip(
      tr("Select one or more routes (Ctrl/Shift) to compare them on the map and in the curves"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(table_);
  connect(table_, &QTableWidget::itemSelectionChanged, this,
          [this] { emit selectionChanged(selectedRows()); });
}

void CandidateList::setInitialUnavailable(const QString& reason) {
  if (initial_ || table_->rowCount() == 0) return;
  if (QTableWidgetItem* item = table_->item(kInitialRouteRow, kRoute)) {
    item->setText(tr("initial route: %1").arg(reason));
    item->setToolTip(reason);
  }
}

void CandidateList::setCandidates(const std::optional<Candidate>& initial,
                                  const std::vector<Candidate>& ranked, TieRule tie_rule,
                                  const QString& planner) {
  const QSignalBlocker block(table_);
  initial_ = initial;
  ranked_ = ranked;
  tie_rule_ = tie_rule;
  planner_ = planner;
  table_->clearContents();
  table_->setRowCount(static_cast<int>(ranked_.size()) + 1);
  QStringList labels;
  for (int row = 0; row < table_->rowCount(); ++row) {
    const Candidate* c = candidateAt(row);
    labels << (row == kInitialRouteRow ? tr("initial") : QString::number(row));
    if (!c) {
      auto* item = new QTableWidgetItem(tr("initial route: predicting..."));
      item->setFlags(Qt::NoItemFlags);
      table_->setItem(row, kRoute, item);
      continue;
    }
    auto* route = new QTableWidgetItem(swatch(routeColor(row)), routeText(c->route));
    const QString note = rankingNote(row);
    table_->setItem(row, kRoute, route);
    table_->setItem(row, kReward, number(c->reward, 0));
    table_->setItem(row, kMargin, number(c->margin, 3));
    for (int column : {kRoute, kReward, kMargin}) table_->item(row, column)->setToolTip(note);
    const QString outcome = c->feasible ? tr("home") : failureText(c->failure, c->failure_time_s);
    auto* outcome_item = new QTableWidgetItem(outcome);
    if (!c->feasible) {
      outcome_item->setForeground(QColor(190, 30, 30));
      outcome_item->setToolTip(
          tr("%1 s of mission time (%2)")
              .arg(c->failure_time_s, 0, 'f', 1)
              .arg(QString::fromUtf8(failureReasonName(c->failure).data())));  // the name pdm prints
    }
    table_->setItem(row, kOutcome, outcome_item);
    table_->setItem(row, kEnergy, number(c->energy_index_end, 3));
    table_->setItem(row, kHealth, number(c->health_index_end, 3));
    table_->setItem(row, kMotorTemp, number(c->max_motor_temp_c, 1));
    table_->setItem(row, kDuration, number(c->duration_s, 0));
  }
  table_->setVerticalHeaderLabels(labels);
  fit_timer_.start(0);  // after the points of no return and P(failure) of the rows are filled in
}

void CandidateList::setNoReturn(int row, const PointOfNoReturn& p, const QString& note) {
  if (row < 0 || row >= table_->rowCount() || !candidateAt(row)) return;
  QTableWidgetItem* item = nullptr;
  switch (p.kind) {
    case PointOfNoReturn::Kind::At:
      item = number(p.t_s, 0);
      item->setToolTip(tr("A direct return home is predicted to get there until %1 s").arg(p.t_s, 0, 'f', 0));
      break;
    case PointOfNoReturn::Kind::Always:
      item = new QTableWidgetItem(tr("always"));
      item->setToolTip(tr("A direct return home gets there from every point of the flight"));
      break;
    case PointOfNoReturn::Kind::Never:
      item = new QTableWidgetItem(tr("never"));
      item->setToolTip(tr("From no point after the fault does a direct return get home"));
      item->setForeground(QColor(190, 30, 30));
      break;
  }
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  if (!note.isEmpty()) {
    QFont f = item->font();
    f.setItalic(true);
    item->setFont(f);
    item->setToolTip(item->toolTip() + QStringLiteral("\n") + note);
  }
  table_->setItem(row, kNoReturn, item);
  fit_timer_.start(0);
}

void CandidateList::setFailureProbability(int row, std::optional<double> p_failure, std::optional<double> upper,
                                          int samples) {
  if (row < 0 || row >= table_->rowCount() || !candidateAt(row)) return;
  auto percent = [&](std::optional<double> v) {
    if (!v) {
      auto* none = new QTableWidgetItem(QStringLiteral("-"));
      none->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      return none;
    }
    QTableWidgetItem* item = number(100.0 * *v, 1);
    item->setText(item->text() + QStringLiteral(" %"));
    item->setToolTip(tr("over %1 Monte-Carlo flights").arg(samples));
    return item;
  };
  QTableWidgetItem* p = percent(p_failure);
  if (p_failure && *p_failure > 0.0) p->setForeground(QColor(190, 30, 30));
  table_->setItem(row, kPFail, p);
  table_->setItem(row, kPFailUpper, percent(upper));
  fit_timer_.start(0);
}

void CandidateList::setUncertaintyColumnsVisible(bool visible) {
  table_->setColumnHidden(kPFail, !visible);
  table_->setColumnHidden(kPFailUpper, !visible);
}

void CandidateList::setPhysicsColumnsVisible(bool visible) {
  for (int column : {kMargin, kEnergy, kHealth, kMotorTemp, kNoReturn})
    table_->setColumnHidden(column, !visible);
  table_->horizontalHeaderItem(kDuration)->setText(visible ? tr("Duration (s)") : tr("Length"));
  table_->horizontalHeaderItem(kDuration)->setToolTip(
      visible ? QString() : tr("The route's length in the instance's own distances; the budget bounds it"));
}

void CandidateList::setBeforeTakeOff(bool before_take_off) {
  before_take_off_ = before_take_off;
  table_->horizontalHeaderItem(kRoute)->setText(before_take_off ? tr("Route from take-off")
                                                                : tr("Route after the fault"));
  table_->horizontalHeaderItem(kReward)->setToolTip(
      before_take_off ? tr("Reward of the whole mission")
                      : tr("Reward of the whole mission, including waypoints reached before the fault"));
}

void CandidateList::clear() {
  setCandidates(std::nullopt, {});
}

QString CandidateList::rankingNote(int row) const {
  if (row == kInitialRouteRow)
    return initial_ ? (before_take_off_
                           ? tr("The initial route as planned, for comparison (not ranked)")
                           : tr("The initial route flown on with the fault, for comparison (not ranked)"))
                    : QString();
  if (row < 1 || row > static_cast<int>(ranked_.size())) return {};
  return QStringLiteral("#%1: ").arg(row) +
         gui::rankingNote(ranked_, static_cast<std::size_t>(row - 1), tie_rule_, planner_);
}

void CandidateList::fitColumns() {
  QHeaderView* header = table_->horizontalHeader();
  const QFontMetrics metrics(header->font());
  for (int c = kReward; c < kColumns; ++c) {
    // The narrowest width that sets the title on two lines at most: the best place to break it.
    const QStringList words = table_->horizontalHeaderItem(c)->text().split(QLatin1Char(' '));
    int title = metrics.horizontalAdvance(words.join(QLatin1Char(' ')));
    for (qsizetype k = 1; k < words.size(); ++k)
      title = std::min(title, std::max(metrics.horizontalAdvance(words.mid(0, k).join(QLatin1Char(' '))),
                                       metrics.horizontalAdvance(words.mid(k).join(QLatin1Char(' ')))));
    // QTableView hides the public QAbstractItemView::sizeHintForColumn.
    const int cells = static_cast<const QAbstractItemView*>(table_)->sizeHintForColumn(c);
    header->resizeSection(c, std::max(cells, title + kHeaderPadding_px));
  }
}

int CandidateList::rowCount() const {
  return table_->rowCount();
}

const Candidate* CandidateList::candidateAt(int row) const {
  if (row == kInitialRouteRow) return initial_ ? &*initial_ : nullptr;
  if (row < 1 || row > static_cast<int>(ranked_.size())) return nullptr;
  return &ranked_[static_cast<std::size_t>(row - 1)];
}

QList<int> CandidateList::selectedRows() const {
  QList<int> rows;
  for (const QModelIndex& i : table_->selectionModel()->selectedRows()) rows << i.row();
  std::sort(rows.begin(), rows.end());
  return rows;
}

void CandidateList::selectRows(const QList<int>& rows) {
  {
    const QSignalBlocker block(table_);
    table_->clearSelection();
    for (int r : rows)
      if (r >= 0 && r < table_->rowCount())
        table_->selectionModel()->select(table_->model()->index(r, 0),
                                         QItemSelectionModel::Select | QItemSelectionModel::Rows);
  }
  emit selectionChanged(selectedRows());
}

}  // namespace pdm::gui
