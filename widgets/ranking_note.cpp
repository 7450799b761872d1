// SPDX-License-Identifier: GPL-3.0-or-later
#include "ranking_note.h"

#include <QCoreApplication>

namespace pdm::gui {
namespace {

QString tr(const char* text) {
  return QCoreApplication::translate("RankingNote", text);
}

QString reward(double r) {
  return QString::number(r, 'g', 6);
}

// What puts `winner` above `loser` under the margin rule, said of the winner ("larger margin 0.19 > 0.12")
// or, when the loser is the row described, of the loser ("smaller margin 0.12 < 0.19").
QString marginRuleReason(const Candidate& winner, const Candidate& loser, bool winner_is_subject) {
  if (winner.failures != loser.failures) {
    const int subject = winner_is_subject ? winner.failures : loser.failures;
    const int other = winner_is_subject ? loser.failures : winner.failures;
    return (winner_is_subject ? tr("fewer failed planning samples %1 < %2")
                              : tr("more failed planning samples %1 > %2"))
        .arg(subject)
        .arg(other);
  }
  if (winner.margin != loser.margin) {
    const auto [s, o] = winner_is_subject ? distinctMargins(winner.margin, loser.margin)
                                          : distinctMargins(loser.margin, winner.margin);
    return (winner_is_subject ? tr("larger margin %1 > %2") : tr("smaller margin %1 < %2")).arg(s, o);
  }
  return winner_is_subject ? tr("found first (same margin)") : tr("found later (same margin)");
}

}  // namespace

std::pair<QString, QString> distinctMargins(double a, double b) {
  for (int d = 2; d < 6; ++d) {
    const QString ta = QString::number(a, 'f', d), tb = QString::number(b, 'f', d);
    if (ta != tb) return {ta, tb};
  }
  return {QString::number(a, 'f', 6), QString::number(b, 'f', 6)};
}

QString rankingNote(const std::vector<Candidate>& ranked, std::size_t index, TieRule rule,
                    const QString& planner) {
  if (index >= ranked.size()) return {};
  const Candidate& c = ranked[index];
  const QString name = planner.isEmpty() ? tr("the planner") : planner;
  if (index == 0) {
    if (ranked.size() == 1) return tr("the only route found that gets home");
    const Candidate& next = ranked[1];
    if (next.reward != c.reward)
      return tr("highest reward: %1 > %2 of #2").arg(reward(c.reward), reward(next.reward));
    if (rule == TieRule::FirstFound) return tr("first found (%1 keeps the paper's rule)").arg(name);
    return tr("same reward as #2; ranked first: %1").arg(marginRuleReason(c, next, true));
  }
  const Candidate& above = ranked[index - 1];
  const QString above_label = QStringLiteral("#%1").arg(index);
  if (c.reward != above.reward)
    return tr("lower reward: %1 < %2 of %3").arg(reward(c.reward), reward(above.reward), above_label);
  // #1 of a first-found planner may lose the margin rule to this one: it won by being found first.
  if (index == 1 && rule == TieRule::FirstFound &&
      scoreBetter({c.reward, c.failures, c.margin}, {above.reward, above.failures, above.margin},
                  TieRule::Margin))
    return tr("same reward as #1, which was found first (%1 keeps the paper's rule), although this one has "
              "the %2")
        .arg(name, marginRuleReason(c, above, true));
  return tr("same reward as %1; ranked lower: %2").arg(above_label, marginRuleReason(above, c, false));
}

}  // namespace pdm::gui
