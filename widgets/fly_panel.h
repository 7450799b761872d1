// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The Fly mode's controls and event timeline: the truth seed and a Fly button (fly the mission again),
// play / pause, step (one telemetry sample), the replay speed (1x, 5x, 20x, 100x of mission time), a time
// bar (a slider in tenths of a second: a click on the groove goes there, an arrow key steps a second; with
// the replay's clock), the outcome, and the events of the flight up to the replay time (newest last, click
// to seek). The owner may take the time bar out (takeTimeBar) and lay it out wider than the panel. Emits
// intents only; the owner moves the replay and calls back setTime(). GUI thread only.
#include <QString>
#include <QWidget>
#include <cstdint>
#include <vector>

class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSpinBox;

namespace pdm::gui {

class ReplaySlider;

struct TimelineEntry {
  double t_s = 0.0;
  QString text;
};

class FlyPanel : public QWidget {
  Q_OBJECT

 public:
  static constexpr double kSpeeds[] = {1.0, 5.0, 20.0, 100.0};

  explicit FlyPanel(QWidget* parent = nullptr);

  void setSeed(std::uint64_t seed);
  [[nodiscard]] std::uint64_t seed() const;
  [[nodiscard]] double speed() const;
  void setSpeed(double speed);
  // A new recording: its length and every event (the list shows those up to the replay time).
  void setFlight(double duration_s, const std::vector<TimelineEntry>& events, const QString& outcome);
  void clearFlight(const QString& status);
  void setTime(double t_s);
  void setPlaying(bool playing);
  // A flight is being computed: Cancel is offered.
  void setFlying(bool flying);
  [[nodiscard]] int shownEvents() const;
  [[nodiscard]] QListWidget* timeline() const { return timeline_; }
  [[nodiscard]] QPushButton* playButton() const { return play_; }
  [[nodiscard]] QPushButton* cancelButton() const { return cancel_; }
  [[nodiscard]] QString timeText() const;
  [[nodiscard]] ReplaySlider* slider() const { return slider_; }
  // Removes the time bar (slider and clock) from the panel's layout and hands it to the caller's layout.
  [[nodiscard]] QWidget* takeTimeBar();
  static constexpr int kSliderStepsPerS = 10;

 signals:
  void flyRequested(std::uint64_t seed);
  void cancelRequested();
  void playToggled();
  void stepRequested();
  void speedChanged(double speed);
  void seekRequested(double t_s);

 private:
  QSpinBox* seed_ = nullptr;
  QPushButton* fly_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* play_ = nullptr;
  QPushButton* step_ = nullptr;
  QComboBox* speed_ = nullptr;
  QWidget* time_bar_ = nullptr;
  ReplaySlider* slider_ = nullptr;
  QLabel* time_ = nullptr;
  QLabel* status_ = nullptr;
  QListWidget* timeline_ = nullptr;
  std::vector<TimelineEntry> events_;
  double duration_s_ = 0.0;
  double t_s_ = 0.0;
  bool updating_ = false;
};

}  // namespace pdm::gui
