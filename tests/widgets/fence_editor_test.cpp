// SPDX-License-Identifier: GPL-3.0-or-later
// The map's fence tool (widgets/fence_editor.h): drawing a polygon, a circle and a rally point, dragging a
// vertex, toggling inclusion and deleting emit one intent each with the whole new fence; the view never
// changes the scene itself; zones are drawn shaded; the station turns the intents into undo commands
// (undo and redo restore the fence exactly) and refuses a no-fly zone over home.
#include <QSignalSpy>
#include <QTest>

#include "document.h"
#include "fence_painter.h"
#include "fence_tools.h"
#include "file_controller.h"
#include "main_window.h"
#include "map_view.h"
#include "widget_test_support.h"

using pdm::gui::FenceEditor;
using pdm::gui::MapView;

Q_DECLARE_METATYPE(pdm::Geofence)
Q_DECLARE_METATYPE(std::vector<pdm::RallyPoint>)

class FenceEditorTest : public QObject {
  Q_OBJECT

  pdm::Scenario scenario_ = pdm::test::loadBundled("paper-10wp-fenced.json");

  pdm::gui::MapScene scene() const {
    pdm::gui::MapScene s;
    s.waypoints = scenario_.waypoints;
    s.initial_route = scenario_.initial_route;
    s.geofence = scenario_.geofence;
    s.rally_points = scenario_.rally_points;
    s.chosen_route = {4, 8, 9, 101};
    return s;
  }

  void show(MapView& view) {
    view.resize(900, 700);
    view.setScene(scene());
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
  }

  static void click(QWidget* w, QPointF at) {
    pdm::test::sendMouse(w, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
    pdm::test::sendMouse(w, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
  }

 private slots:
  void initTestCase() {
    qRegisterMetaType<pdm::Geofence>();
    qRegisterMetaType<std::vector<pdm::RallyPoint>>();
  }

  void drawingAPolygonEmitsTheFenceWithItAdded() {
    MapView view;
    show(view);
    FenceEditor* editor = view.fenceEditor();
    QSignalSpy edited(editor, &FenceEditor::geofenceEdited);
    editor->setTool(FenceEditor::Tool::AddPolygon);
    const QPointF a = view.toScreen(-3000, -2000), b = view.toScreen(-2000, -2000),
                  c = view.toScreen(-2500, -1200);
    click(&view, a);
    click(&view, b);
    click(&view, c);
    QCOMPARE(editor->sketch().size(), 3u);
    QTest::keyClick(&view, Qt::Key_Return);
    QCOMPARE(edited.count(), 1);
    const auto fence = edited[0][0].value<pdm::Geofence>();
    QCOMPARE(fence.polygons.size(), scenario_.geofence->polygons.size() + 1);
    QVERIFY(!fence.polygons.back().inclusion);
    QVERIFY(std::abs(fence.polygons.back().points[0].x_m + 3000.0) < 20.0);
    QCOMPARE(edited[0][1].toString(), QStringLiteral("Add no-fly polygon"));
    // The view asks; the scene is unchanged until the owner answers.
    QCOMPARE(view.scene().geofence->polygons.size(), scenario_.geofence->polygons.size());
    QVERIFY(editor->sketch().empty());
  }

  void aCircleIsPressedAtItsCentreAndDraggedOut() {
    MapView view;
    show(view);
    FenceEditor* editor = view.fenceEditor();
    QSignalSpy edited(editor, &FenceEditor::geofenceEdited);
    editor->setTool(FenceEditor::Tool::AddCircle);
    pdm::test::drag(&view, view.toScreen(-3000, 6000), view.toScreen(-2500, 6000));
    QCOMPARE(edited.count(), 1);
    const auto fence = edited[0][0].value<pdm::Geofence>();
    QCOMPARE(fence.circles.size(), 2u);
    QVERIFY(std::abs(fence.circles.back().radius_m - 500.0) < 20.0);
  }

  void draggingAVertexTogglingAndDeletingAreOneIntentEach() {
    MapView view;
    show(view);
    FenceEditor* editor = view.fenceEditor();
    QSignalSpy edited(editor, &FenceEditor::geofenceEdited);
    editor->setTool(FenceEditor::Tool::Edit);
    const auto& poly = scenario_.geofence->polygons[1];  // the no-fly polygon
    const QPointF inside = view.toScreen(-1200, 2400);
    click(&view, inside);
    QCOMPARE(editor->selection().kind, FenceEditor::Selection::Kind::Polygon);
    QCOMPARE(editor->selection().index, 1);
    QCOMPARE(edited.count(), 0);  // a click selects, it does not edit
    const QPointF vertex = view.toScreen(poly.points[0].x_m, poly.points[0].y_m);
    pdm::test::drag(&view, vertex, vertex + QPointF(-30, 20));
    QCOMPARE(edited.count(), 1);
    QVERIFY(edited[0][0].value<pdm::Geofence>().polygons[1].points[0].x_m < poly.points[0].x_m - 100.0);
    QTest::keyClick(&view, Qt::Key_I);
    QCOMPARE(edited.count(), 2);
    QVERIFY(edited[1][0].value<pdm::Geofence>().polygons[1].inclusion);
    QTest::keyClick(&view, Qt::Key_Delete);
    QCOMPARE(edited.count(), 3);
    QCOMPARE(edited[2][0].value<pdm::Geofence>().polygons.size(), 1u);
  }

  // The inclusion fence holds the whole mission: a drag inside it pans the map until the fence is picked
  // by its edge; then a drag inside moves it whole, one intent.
  void theInclusionFenceMovesOnlyOnceSelectedByItsEdge() {
    MapView view;
    show(view);
    FenceEditor* editor = view.fenceEditor();
    QSignalSpy edited(editor, &FenceEditor::geofenceEdited);
    editor->setTool(FenceEditor::Tool::Edit);
    const QPointF empty = view.toScreen(4000, 0);  // inside the inclusion fence only
    const QPointF before = view.toScreen(0, 0);
    pdm::test::drag(&view, empty, empty + QPointF(60, 0));
    QCOMPARE(edited.count(), 0);
    QCOMPARE(editor->selection().kind, FenceEditor::Selection::Kind::None);
    QVERIFY(std::abs(view.toScreen(0, 0).x() - before.x() - 60.0) < 1.0);  // the map panned
    click(&view, view.toScreen(7000, 0));  // the fence's east edge
    QCOMPARE(editor->selection().kind, FenceEditor::Selection::Kind::Polygon);
    QCOMPARE(editor->selection().index, 0);
    const QPointF inside = view.toScreen(4000, 0);
    pdm::test::drag(&view, inside, inside + QPointF(40, 0));
    QCOMPARE(edited.count(), 1);
    const auto moved = edited[0][0].value<pdm::Geofence>().polygons[0];
    QVERIFY(moved.points[0].x_m > scenario_.geofence->polygons[0].points[0].x_m + 100.0);
  }

  void rallyPointsAreAddedAndMoved() {
    MapView view;
    show(view);
    FenceEditor* editor = view.fenceEditor();
    QSignalSpy rally(editor, &FenceEditor::rallyPointsEdited);
    editor->setTool(FenceEditor::Tool::AddRallyPoint);
    click(&view, view.toScreen(-2000, -3000));
    QCOMPARE(rally.count(), 1);
    const auto points = rally[0][0].value<std::vector<pdm::RallyPoint>>();
    QCOMPARE(points.size(), 2u);
    QCOMPARE(points.back().id, 102);  // above every waypoint and rally id
    editor->setTool(FenceEditor::Tool::Edit);
    const QPointF field = view.toScreen(3000, 5500);
    pdm::test::drag(&view, field, field + QPointF(40, 0));
    QCOMPARE(rally.count(), 2);
    QVERIFY(rally[1][0].value<std::vector<pdm::RallyPoint>>()[0].x_m > 3100.0);
  }

  void zonesAreShadedAndRallyPointsFlagged() {
    MapView view;
    show(view);
    const QImage image = view.grab().toImage();
    pdm::test::keepScreenshot(image, "fence-map");
    // Inside the no-fly circle at (2800, 370): the red tint of an exclusion zone.
    const QColor inside = image.pixelColor(view.toScreen(2800, 500).toPoint());
    QVERIFY2(inside.red() > inside.green() + 15, qPrintable(inside.name()));
    QVERIFY(pdm::test::hasColourNear(image, view.toScreen(3000, 5500) + QPointF(6, -18),
                                     pdm::gui::FencePainter::kRally, 4));
  }

  void theStationMakesEachGestureOneUndoStep() {
    pdm::station::MainWindow::Options o;
    o.interactive = false;
    pdm::station::MainWindow window(o);
    window.resize(1400, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.files()->openFile(pdm::test::scenarioPath("paper-10wp-fenced.json")));
    pdm::station::Document* doc = window.document();
    const pdm::Scenario before = doc->scenario();
    pdm::station::FenceTools* tools = window.fenceTools();
    pdm::Geofence bigger = *before.geofence;
    bigger.circles[0].radius_m = 450;
    tools->setGeofence(bigger, QStringLiteral("Resize fence circle"));
    QCOMPARE(doc->scenario().geofence->circles[0].radius_m, 450.0);
    QCOMPARE(doc->undoStack()->undoText(), QStringLiteral("Resize fence circle"));
    doc->undoStack()->undo();
    QCOMPARE(doc->scenario(), before);
    doc->undoStack()->redo();
    QCOMPARE(doc->scenario().geofence->circles[0].radius_m, 450.0);
    // A no-fly zone over home is refused, as in a file: nothing is pushed.
    pdm::Geofence over_home = bigger;
    over_home.circles.push_back({false, 0, 0, 300});
    const int steps = doc->undoStack()->count();
    tools->setGeofence(over_home, QStringLiteral("Add no-fly circle"));
    QCOMPARE(doc->undoStack()->count(), steps);
    tools->setRallyPoints({}, QStringLiteral("Remove rally point 101"));
    QVERIFY(doc->scenario().rally_points.empty());
    doc->undoStack()->undo();
    QCOMPARE(doc->scenario().rally_points.size(), 1u);
    // The map's tool actions choose the editor's tool.
    tools->toolAction(FenceEditor::Tool::AddCircle)->trigger();
    QCOMPARE(window.mapView()->fenceEditor()->tool(), FenceEditor::Tool::AddCircle);
    tools->toolAction(FenceEditor::Tool::AddCircle)->trigger();
    QCOMPARE(window.mapView()->fenceEditor()->tool(), FenceEditor::Tool::Off);
  }
};

PDM_WIDGET_TEST_MAIN(FenceEditorTest)
#include "fence_editor_test.moc"
