// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The ranked candidate routes of a plan, with the initial route (flown on with the fault) as row 0 for
// comparison: route, reward, margin (the tie-break of equal rewards), outcome in words, energy and health
// indices at the end, hottest motor, duration, the point of no return and, under uncertainty, P(failure) with
// its bound (given per row once predicted), and the colour the route has on the map and in the curves. Each
// ranked row's tool tip says which rule put it where it is (ranking_note.h). Selecting rows emits
// selectionChanged(rows).
// Shows copies; GUI thread only.
#include <QList>
#include <QTimer>
#include <QWidget>
#include <optional>
#include <vector>

#include "mission/point_of_no_return.h"
#include "planning/plan_result.h"

class QTableWidget;

namespace pdm::gui {

class CandidateList : public QWidget {
  Q_OBJECT

 public:
  explicit CandidateList(QWidget* parent = nullptr);

  // Row 0: the initial route (when given); rows 1..n: `ranked` in order (best first), #1 chosen by `tie_rule`
  // among equal rewards by the planner named `planner` (PlanResult::tie_rule and planner).
  void setCandidates(const std::optional<Candidate>& initial, const std::vector<Candidate>& ranked,
                     TieRule tie_rule = TieRule::Margin, const QString& planner = {});
  void clear();
  // Row 0 without an initial candidate says why (e.g. the mission cannot be flown) instead of "predicting".
  void setInitialUnavailable(const QString& reason);
  // Fills the point-of-no-return cell of a row shown by setCandidates (row 0: the initial route). A
  // non-empty `note` (the point at a risk level) is shown in italics and added to the tool tip.
  void setNoReturn(int row, const PointOfNoReturn& no_return, const QString& note = {});
  // Fills the P(failure) cells of a row: the Monte-Carlo estimate over `samples` flights and its one-sided
  // 95 % Clopper-Pearson bound; nullopt: not predicted under uncertainty ("-").
  void setFailureProbability(int row, std::optional<double> p_failure, std::optional<double> upper, int samples);
  // Shows the P(failure) columns (the mission has an uncertainty block) or hides them.
  void setUncertaintyColumnsVisible(bool visible);
  // Before take-off (no fault) the routes are the whole mission from home: the headers say so.
  void setBeforeTakeOff(bool before_take_off);
  // A kinematic scenario's routes are planned, never flown (docs/planning.md section 12): without the
  // physics the margin, energy, health, motor and no-return columns are hidden and the duration is the
  // length.
  void setPhysicsColumnsVisible(bool visible);
  [[nodiscard]] int rowCount() const;
  // The candidate of a row (row 0 is the initial route), nullptr when absent.
  [[nodiscard]] const Candidate* candidateAt(int row) const;
  // Why the route of `row` stands where it does (its tool tip), e.g. "#2: same reward as #1; ranked lower:
  // smaller margin 0.12 < 0.19"; empty for an empty row.
  [[nodiscard]] QString rankingNote(int row) const;
  [[nodiscard]] QList<int> selectedRows() const;
  void selectRows(const QList<int>& rows);
  [[nodiscard]] QTableWidget* table() const { return table_; }
  // Sizes the figures' columns to their contents and their headers' widest word (the headers wrap); done
  // on the next event-loop turn after a change.
  void fitColumns();

 signals:
  void selectionChanged(const QList<int>& rows);

 private:
  std::optional<Candidate> initial_;
  std::vector<Candidate> ranked_;
  TieRule tie_rule_ = TieRule::Margin;
  QString planner_;
  bool before_take_off_ = false;
  QTableWidget* table_;
  QTimer fit_timer_;
};

}  // namespace pdm::gui
