// SPDX-License-Identifier: GPL-3.0-or-later
#include "fly_panel.h"

#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "failure_text.h"
#include "replay_slider.h"

namespace pdm::gui {
namespace {

QString clockText(double t_s) {
  return missionClock(t_s);
}

}  // namespace

FlyPanel::FlyPanel(QWidget* parent) : QWidget(parent) {
  seed_ = new QSpinBox(this);
  seed_->setObjectName(QStringLiteral("flySeed"));
  seed_->setRange(0, 2147483647);
  seed_->setValue(1);
  seed_->setToolTip(
      tr("The truth seed: the hidden truth, the sensors' noise and DM's samples follow from it"));
  fly_ = new QPushButton(tr("Fly"), this);
  fly_->setObjectName(QStringLiteral("flyButton"));
  fly_->setToolTip(tr("Rehearse the mission with this seed (computed off the GUI thread)"));
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setObjectName(QStringLiteral("flyCancel"));
  cancel_->setToolTip(tr("Stop computing the flight; the previous replay stays"));
  cancel_->setEnabled(false);
  play_ = new QPushButton(tr("Play"), this);
  play_->setObjectName(QStringLiteral("flyPlay"));
  step_ = new QPushButton(tr("Step"), this);
  step_->setObjectName(QStringLiteral("flyStep"));
  step_->setToolTip(tr("Pause and show the next telemetry sample"));
  speed_ = new QComboBox(this);
  speed_->setObjectName(QStringLiteral("flySpeed"));
  for (double s : kSpeeds) speed_->addItem(QStringLiteral("%1×").arg(s), s);
  speed_->setCurrentIndex(1);
  time_bar_ = new QWidget(this);
  time_bar_->setObjectName(QStringLiteral("flyTimeBar"));
  slider_ = new ReplaySlider(time_bar_);
  slider_->setObjectName(QStringLiteral("flySlider"));
  slider_->setSingleStep(kSliderStepsPerS);     // an arrow key: one second
  slider_->setPageStep(60 * kSliderStepsPerS);  // Page Up / Down: a minute
  slider_->setToolTip(
      tr("Replay time: drag, click anywhere on the groove to go there, arrow keys for a second"));
  time_ = new QLabel(time_bar_);
  time_->setObjectName(QStringLiteral("flyTime"));
  time_->setMinimumWidth(110);
  status_ = new QLabel(tr("Press Fly to rehearse the mission"), this);
  status_->setObjectName(QStringLiteral("flyStatus"));
  status_->setWordWrap(true);
  timeline_ = new QListWidget(this);
  timeline_->setObjectName(QStringLiteral("flyTimeline"));
  timeline_->setWordWrap(true);
  timeline_->setToolTip(tr("What happened up to the replay time; click an event to go to it"));

  auto* controls = new QGridLayout;
  controls->addWidget(new QLabel(tr("Seed"), this), 0, 0);
  controls->addWidget(seed_, 0, 1);
  controls->addWidget(fly_, 0, 2);
  controls->addWidget(cancel_, 0, 3);
  controls->addWidget(play_, 1, 0);
  controls->addWidget(step_, 1, 1);
  controls->addWidget(speed_, 1, 2);
  auto* time_row = new QHBoxLayout(time_bar_);
  time_row->setContentsMargins(0, 0, 0, 0);
  time_row->addWidget(slider_, 1);
  time_row->addWidget(time_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(controls);
  layout->addWidget(time_bar_);
  layout->addWidget(status_);
  layout->addWidget(new QLabel(tr("Events"), this));
  layout->addWidget(timeline_, 1);

  connect(fly_, &QPushButton::clicked, this, [this] { emit flyRequested(seed()); });
  connect(cancel_, &QPushButton::clicked, this, &FlyPanel::cancelRequested);
  connect(play_, &QPushButton::clicked, this, &FlyPanel::playToggled);
  connect(step_, &QPushButton::clicked, this, &FlyPanel::stepRequested);
  connect(speed_, &QComboBox::currentIndexChanged, this, [this] { emit speedChanged(speed()); });
  connect(slider_, &QSlider::valueChanged, this, [this](int v) {
    if (!updating_) emit seekRequested(static_cast<double>(v) / kSliderStepsPerS);
  });
  connect(timeline_, &QListWidget::itemActivated, this,
          [this](QListWidgetItem* item) { emit seekRequested(item->data(Qt::UserRole).toDouble()); });
  connect(timeline_, &QListWidget::itemClicked, this,
          [this](QListWidgetItem* item) { emit seekRequested(item->data(Qt::UserRole).toDouble()); });
  clearFlight(status_->text());
}

QWidget* FlyPanel::takeTimeBar() {
  layout()->removeWidget(time_bar_);
  return time_bar_;
}

void FlyPanel::setSeed(std::uint64_t seed) {
  seed_->setValue(static_cast<int>(std::min<std::uint64_t>(seed, 2147483647u)));
}

std::uint64_t FlyPanel::seed() const {
  return static_cast<std::uint64_t>(seed_->value());
}

double FlyPanel::speed() const {
  return speed_->currentData().toDouble();
}

void FlyPanel::setSpeed(double speed) {
  const int i = speed_->findData(speed);
  if (i >= 0) speed_->setCurrentIndex(i);
}

void FlyPanel::setFlight(double duration_s, const std::vector<TimelineEntry>& events,
                         const QString& outcome) {
  events_ = events;
  duration_s_ = duration_s;
  status_->setText(outcome);
  updating_ = true;
  slider_->setRange(0, static_cast<int>(std::ceil(duration_s * kSliderStepsPerS)));
  updating_ = false;
  for (QWidget* w :
       {static_cast<QWidget*>(play_), static_cast<QWidget*>(step_), static_cast<QWidget*>(slider_)})
    w->setEnabled(true);
  timeline_->clear();
  t_s_ = -1.0;
  setTime(0.0);
}

void FlyPanel::setFlying(bool flying) {
  cancel_->setEnabled(flying);
}

void FlyPanel::clearFlight(const QString& status) {
  events_.clear();
  duration_s_ = 0.0;
  status_->setText(status);
  timeline_->clear();
  for (QWidget* w :
       {static_cast<QWidget*>(play_), static_cast<QWidget*>(step_), static_cast<QWidget*>(slider_)})
    w->setEnabled(false);
  time_->setText(QString());
}

void FlyPanel::setTime(double t_s) {
  t_s_ = t_s;
  updating_ = true;
  slider_->setValue(static_cast<int>(std::lround(t_s * kSliderStepsPerS)));
  updating_ = false;
  time_->setText(timeText());
  // The events up to now, newest last: the list grows as the replay goes on and shrinks on a seek back.
  std::size_t shown = 0;
  while (shown < events_.size() && events_[shown].t_s <= t_s + 1e-9) ++shown;
  while (static_cast<std::size_t>(timeline_->count()) > shown)
    delete timeline_->takeItem(timeline_->count() - 1);
  for (auto i = static_cast<std::size_t>(timeline_->count()); i < shown; ++i) {
    auto* item = new QListWidgetItem(events_[i].text, timeline_);
    item->setData(Qt::UserRole, events_[i].t_s);
  }
  if (timeline_->count() > 0) timeline_->scrollToBottom();
}

void FlyPanel::setPlaying(bool playing) {
  play_->setText(playing ? tr("Pause") : tr("Play"));
}

int FlyPanel::shownEvents() const {
  return timeline_->count();
}

QString FlyPanel::timeText() const {
  return tr("%1 / %2").arg(clockText(t_s_), clockText(duration_s_));
}

}  // namespace pdm::gui
