// SPDX-License-Identifier: GPL-3.0-or-later
// Map label placement: a lone label keeps its place north-east of the marker; crowded labels move to a free
// side instead of covering each other or another marker; a label steps off the chosen route; a label at the
// edge of the view turns inwards;
// when every side is taken the least-covered one is used. Pure geometry, no painting.
#include <QTest>

#include "label_placer.h"

using pdm::gui::LabelPlacer;

namespace {

constexpr double kRadius = 9.0;
const QSizeF kLabel(80, 14);
const QRectF kView(0, 0, 800, 600);

QRectF marker(QPointF c) {
  return {c.x() - kRadius, c.y() - kRadius, 2 * kRadius, 2 * kRadius};
}

bool overlaps(const QRectF& a, const QRectF& b) {
  return a.intersected(b).isValid();
}

}  // namespace

class LabelPlacerTest : public QObject {
  Q_OBJECT

 private slots:
  void aLoneLabelSitsNorthEastOfItsMarker() {
    const QPointF c(400, 300);
    LabelPlacer placer(kView, {marker(c)});
    const QRectF box = placer.place(c, kRadius, kLabel);
    QCOMPARE(box.size(), kLabel);
    QVERIFY(box.left() > c.x() + kRadius);  // right of the marker
    QVERIFY(box.bottom() < c.y());          // above its centre
    QVERIFY(!overlaps(box, marker(c)));
  }

  void crowdedLabelsNeitherCoverEachOtherNorAMarker() {
    // Three markers in a row 40 px apart: north-east labels (80 px wide) would run into each other.
    const QVector<QPointF> centres{{300, 300}, {340, 300}, {380, 300}};
    QVector<QRectF> markers;
    for (const QPointF& c : centres) markers.push_back(marker(c));
    LabelPlacer placer(kView, markers);
    QVector<QRectF> boxes;
    for (const QPointF& c : centres) boxes.push_back(placer.place(c, kRadius, kLabel));
    for (int i = 0; i < boxes.size(); ++i) {
      for (const QRectF& m : markers) QVERIFY2(!overlaps(boxes[i], m), qPrintable(QString::number(i)));
      for (int j = i + 1; j < boxes.size(); ++j)
        QVERIFY2(!overlaps(boxes[i], boxes[j]), qPrintable(QString("%1 and %2").arg(i).arg(j)));
    }
    // Crowded indeed: north-east of their markers, as all labels were drawn before, two would collide.
    LabelPlacer lone(kView, {});
    const QRectF ne0 = lone.place(centres[0], kRadius, kLabel);
    LabelPlacer lone2(kView, {});
    QVERIFY(overlaps(ne0, lone2.place(centres[1], kRadius, kLabel)));
  }

  void aLabelStepsOffTheChosenRoute() {
    const QPointF c(400, 300);
    // The route leaves the marker towards the north-east, through the usual place of its label.
    const QLineF route(c, c + QPointF(200, -200));
    LabelPlacer placer(kView, {marker(c)});
    placer.keepClear(route);
    const QRectF box = placer.place(c, kRadius, kLabel);
    for (double f = 0.0; f <= 1.0; f += 0.01) QVERIFY(!box.contains(route.pointAt(f)));
  }

  void aLabelAtTheRightEdgeTurnsInwards() {
    const QPointF c(kView.right() - 20, 300);
    LabelPlacer placer(kView, {marker(c)});
    const QRectF box = placer.place(c, kRadius, kLabel);
    QVERIFY(kView.contains(box));
    QVERIFY(box.right() < c.x());
  }

  void withEverySideTakenTheLeastCoveredIsUsed() {
    const QPointF c(400, 300);
    // Everything is taken down to 7 px below the top of the south position: south is half free, the
    // south-east and south-west ones only 1 px, the rest not at all.
    const double free_from = c.y() + kRadius + 2 + 7;
    LabelPlacer placer(kView, {marker(c), QRectF(0, 0, 800, free_from)});
    const QRectF box = placer.place(c, kRadius, kLabel);
    QCOMPARE(box.size(), kLabel);  // never dropped
    QCOMPARE(box.top(), c.y() + kRadius + 2);
    QCOMPARE(box.center().x(), c.x());
    // A second label at the same marker does not land on the first.
    LabelPlacer twice(kView, {marker(c)});
    const QRectF first = twice.place(c, kRadius, kLabel);
    QVERIFY(!overlaps(first, twice.place(c, kRadius, kLabel)));
  }
};

QTEST_GUILESS_MAIN(LabelPlacerTest)
#include "label_placer_test.moc"
