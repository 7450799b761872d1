// SPDX-License-Identifier: GPL-3.0-or-later
#include "leg_table.h"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "failure_text.h"

namespace pdm::gui {
namespace {

const QColor kFailed(190, 30, 30);

QTableWidgetItem* number(double v, int decimals) {
  auto* item = new QTableWidgetItem(QString::number(v, 'f', decimals));
  item->setData(Qt::UserRole, v);
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

QTableWidgetItem* text(const QString& s, Qt::Alignment align = Qt::AlignRight | Qt::AlignVCenter) {
  auto* item = new QTableWidgetItem(s);
  item->setTextAlignment(align);
  return item;
}

QString legFailureText(const LegRow& r) {
  return QObject::tr("%1: the leg does not arrive").arg(failureText(r.failure, r.end_t_s));
}

}  // namespace

LegTable::LegTable(QWidget* parent)
    : QWidget(parent), summary_(new QLabel(this)), table_(new QTableWidget(this)) {
  summary_->setObjectName("legSummary");
  summary_->setTextFormat(Qt::RichText);
  summary_->setWordWrap(true);  // a long route must not widen the dock
  table_->setObjectName("legTable");
  table_->setColumnCount(kColumns);
  table_->setHorizontalHeaderLabels({tr("From"), tr("To"), tr("Time (s)"), tr("Energy (Wh)"), tr("SoC (%)"),
                                     tr("Motor (°C)"), tr("Margin")});
  table_->horizontalHeaderItem(kFrom)->setToolTip(
      tr("The waypoint left; 'fault' is the point where the fault was diagnosed and the route begins"));
  table_->horizontalHeaderItem(kDuration)->setToolTip(tr("Flight time of the leg, to arrival (or failure)"));
  table_->horizontalHeaderItem(kEnergy)->setToolTip(
      tr("Energy the pack gives up over the leg: the drop of its stored energy, i.e. what it delivers to the "
         "motors plus its own resistive heat. The legs add up to the route's energy"));
  table_->horizontalHeaderItem(kSoc)->setToolTip(tr("State of charge when the target is reached"));
  table_->horizontalHeaderItem(kMotorTemp)
      ->setToolTip(tr("Housing temperature of the hotter motor when the target is reached"));
  table_->horizontalHeaderItem(kMargin)->setToolTip(
      tr("Lowest min(h_e, h_h) over the leg: energy index and health index, whichever is tighter. The lowest "
         "row is the route's safety margin"));
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->setVisible(false);
  table_->verticalHeader()->setDefaultSectionSize(22);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  layout->addWidget(summary_);
  layout->addWidget(table_);
  clear();
}

void LegTable::setLegs(const QString& route_label, const QColor& color, const std::vector<LegRow>& legs) {
  table_->clearContents();
  table_->setRowCount(static_cast<int>(legs.size()));
  double duration_s = 0.0, energy_wh = 0.0, margin = 1.0;
  const LegRow* failed = nullptr;
  for (int row = 0; row < table_->rowCount(); ++row) {
    const LegRow& r = legs[static_cast<std::size_t>(row)];
    duration_s += r.duration_s;
    energy_wh += r.energy_wh;
    margin = std::min(margin, r.margin);
    table_->setItem(row, kFrom, text(r.from_id ? QString::number(*r.from_id) : tr("fault")));
    table_->setItem(row, kTo, text(QString::number(r.to_id)));
    table_->setItem(row, kDuration, number(r.duration_s, 0));
    table_->setItem(row, kEnergy, number(r.energy_wh, 1));
    if (r.arrived()) {
      table_->setItem(row, kSoc, number(100.0 * r.soc_arrival.value_or(0.0), 1));
      table_->setItem(row, kMotorTemp, number(r.motor_temp_arrival_c.value_or(0.0), 1));
    } else {
      failed = &r;
      for (int c : {kSoc, kMotorTemp}) {
        QTableWidgetItem* item = text(tr("fails"));
        item->setToolTip(legFailureText(r));
        table_->setItem(row, c, item);
      }
    }
    table_->setItem(row, kMargin, number(r.margin, 3));
    if (!r.arrived())
      for (int c = 0; c < kColumns; ++c) table_->item(row, c)->setForeground(kFailed);
  }
  QString line = tr("%1: %2 legs, %3 s, %4 Wh, margin %5")
                     .arg(route_label)
                     .arg(legs.size())
                     .arg(duration_s, 0, 'f', 0)
                     .arg(energy_wh, 0, 'f', 1)
                     .arg(margin, 0, 'f', 3);
  if (failed) line += tr(" · fails: %1").arg(failureText(failed->failure, failed->end_t_s));
  summary_text_ = line;
  // The square in the route's colour ties the table to its track and curves.
  summary_->setText(
      QStringLiteral("<span style='color:%1'>&#9632;</span> %2").arg(color.name(), line.toHtmlEscaped()));
}

void LegTable::clear(const QString& why) {
  table_->clearContents();
  table_->setRowCount(0);
  summary_text_ = why.isEmpty() ? tr("No route selected: select a candidate to see its legs") : why;
  summary_->setText(summary_text_.toHtmlEscaped());
}

int LegTable::rowCount() const {
  return table_->rowCount();
}

QString LegTable::summary() const {
  return summary_text_;
}

}  // namespace pdm::gui
