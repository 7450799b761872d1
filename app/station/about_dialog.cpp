// SPDX-License-Identifier: GPL-3.0-or-later
#include "about_dialog.h"

#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QIcon>
#include <QLabel>
#include <QVBoxLayout>

#include "library_versions.h"
#include "pdm_version.h"
#include "time_series_plot.h"

namespace pdm::station {

AboutDialog::AboutDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("About PDM Station"));
  auto* icon = new QLabel(this);
  icon->setPixmap(QIcon(":/icons/pdm-station.svg").pixmap(64, 64));
  auto* text = new QLabel(this);
  text->setObjectName("aboutText");
  text->setTextFormat(Qt::RichText);
  text->setWordWrap(true);
  text->setText(
      tr("<h3>PDM Station %1</h3>"
         "<p>Prognostic decision making for UAV mission replanning: after an in-flight motor fault it "
         "predicts battery, temperature, energy and health along candidate routes and replans the "
         "mission to collect the most reward while still getting home.</p>"
         "<p>Licensed under the GNU General Public License, version 3 or later.</p>%2")
          .arg(QStringLiteral(PDM_VERSION_STRING), versionsText().toHtmlEscaped().replace("\n", "<br>")));
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* row = new QHBoxLayout;
  row->addWidget(icon, 0, Qt::AlignTop);
  row->addWidget(text, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(buttons);
  resize(480, 300);
}

QString AboutDialog::versionsText() {
  return tr("Qt %1 (built with %2)\nQCustomPlot %3\nSUNDIALS %4 (CVODE)\nEigen %5")
      .arg(QString::fromLatin1(qVersion()), QStringLiteral(QT_VERSION_STR),
           gui::TimeSeriesPlot::libraryVersion(), QString::fromStdString(sundialsVersion()),
           QString::fromStdString(eigenVersion()));
}

}  // namespace pdm::station
