// SPDX-License-Identifier: GPL-3.0-or-later
// The offline map background, offscreen: a generated slippy-tile folder around a home is drawn under the
// map where core geodesy puts each tile (a tile of a distinctive colour shows at the pixel of its centre and
// nowhere else), the zoom level follows the view's scale, missing tiles leave the plain background, and
// without a folder the map is the metric grid. The folder is a persisted setting the main window applies.
#include <QDir>
#include <QLineEdit>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include "io/geodesy.h"
#include "main_window.h"
#include "map_view.h"
#include "settings_dialog.h"
#include "slippy_tile_math.h"
#include "station_settings.h"
#include "widget_test_support.h"

using pdm::gui::MapView;
using pdm::gui::SlippyTileMath;

namespace {

const pdm::GeoHome kHome{47.3769, 8.5417, 408.0};  // Zurich
const QColor kTileBlue(150, 195, 235);             // the ordinary tiles: a colour the map itself never paints
const QColor kMarked(230, 0, 200);                 // magenta: no other part of the map uses it
const QColor kCoarseGreen(0, 150, 60);

void writeTile(const QString& root, int z, int x, int y, const QColor& colour) {
  const QString dir = QStringLiteral("%1/%2/%3").arg(root).arg(z).arg(x);
  QVERIFY(QDir().mkpath(dir));
  QImage tile(SlippyTileMath::kTilePixels, SlippyTileMath::kTilePixels, QImage::Format_RGB32);
  tile.fill(colour);
  QVERIFY(tile.save(QStringLiteral("%1/%2.png").arg(dir).arg(y)));
}

}  // namespace

class OfflineMapTest : public QObject {
  Q_OBJECT

  QTemporaryDir tiles_;
  pdm::gui::TileId home_tile_;

  void showAround(MapView& view, const QString& tile_dir, double metres_per_px, QPointF centre = {0, 0}) {
    pdm::gui::MapScene scene;
    scene.home = kHome;
    view.resize(900, 700);
    view.setScene(scene);
    view.setTileDirectory(tile_dir);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setViewport(centre, 1.0 / metres_per_px);
  }

  // Screen rectangle of a zoom-15 tile, through the same geodesy the application uses.
  QRectF screenRectOf(const MapView& view, int x, int y) const {
    const pdm::LocalFrame frame(kHome);
    auto screen = [&](double tx, double ty) {
      const auto ll = SlippyTileMath::latLonAt(tx, ty, 15);
      const pdm::LocalPoint p = frame.toLocal(ll.lat_deg, ll.lon_deg, kHome.alt_amsl_m);
      return view.toScreen(p.x_m, p.y_m);
    };
    return QRectF(screen(x, y), screen(x + 1, y + 1)).normalized();
  }

  static int countColour(const QImage& image, const QColor& c, const QRectF& inside, bool want_inside) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x)
        if (inside.contains(QPointF(x + 0.5, y + 0.5)) == want_inside &&
            pdm::test::colourClose(image.pixelColor(x, y), c, 30))
          ++n;
    return n;
  }

 private slots:
  void initTestCase() {
    QVERIFY(tiles_.isValid());
    home_tile_ = SlippyTileMath::tileAt(kHome.lat_deg, kHome.lon_deg, 15);
    // Zoom 15: 3 x 3 grey tiles around home, the one east of home's tile marked.
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        writeTile(tiles_.path(), 15, home_tile_.x + dx, home_tile_.y + dy,
                  dx == 1 && dy == 0 ? kMarked : kTileBlue);
    // Zoom 14: the tiles around home in green, for the zoom choice.
    const auto coarse = SlippyTileMath::tileAt(kHome.lat_deg, kHome.lon_deg, 14);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        writeTile(tiles_.path(), 14, coarse.x + dx, coarse.y + dy, kCoarseGreen);
  }

  void theMarkedTileIsDrawnWhereGeodesyPutsItAndNowhereElse() {
    MapView view;
    // 1.3 zoom-15 pixels per screen pixel: zoom 15 is the nearer level (zoom 14 has 2), its tiles are
    // 197 px and the marked one lies whole in the view.
    showAround(view, tiles_.path(), 1.3 * SlippyTileMath::metresPerPixel(kHome.lat_deg, 15));
    QCOMPARE(view.tileLayer().zoomLevels(), (std::vector<int>{14, 15}));
    QCOMPARE(view.tileLayer().zoomFor(view.transform(), pdm::LocalFrame(kHome)), 15);
    const QImage image = view.grab().toImage();
    pdm::test::keepScreenshot(image, "offline_map_z15");

    // The centre of the marked tile, from the standard tile formula and core geodesy.
    const auto centre = SlippyTileMath::latLonAt(home_tile_.x + 1.5, home_tile_.y + 0.5, 15);
    const pdm::LocalPoint local =
        pdm::LocalFrame(kHome).toLocal(centre.lat_deg, centre.lon_deg, kHome.alt_amsl_m);
    const QPointF at = view.toScreen(local.x_m, local.y_m);
    QVERIFY2(view.rect().contains(at.toPoint()), "the marked tile's centre is in view");
    QVERIFY(pdm::test::hasColourNear(image, at, kMarked, 1, 30));
    // Home's own tile is grey at home.
    QVERIFY(pdm::test::hasColourNear(image, view.toScreen(0, 0) + QPointF(-20, 20), kTileBlue, 1, 30));

    const QRectF marked = screenRectOf(view, home_tile_.x + 1, home_tile_.y);
    QVERIFY(std::abs(marked.width() - 256 / 1.3) < 2.0 && std::abs(marked.height() - 256 / 1.3) < 2.0);
    QVERIFY(QRectF(view.rect()).contains(marked));
    const int outside = countColour(image, kMarked, marked.adjusted(-2, -2, 2, 2), false);
    QVERIFY2(outside == 0, qPrintable(QString("%1 marked pixels outside the tile").arg(outside)));
    const int inside = countColour(image, kMarked, marked.adjusted(2, 2, -2, -2), true);
    const double area = (marked.width() - 4) * (marked.height() - 4);
    QVERIFY2(inside > 0.8 * area,
             qPrintable(QString("only %1 of %2 tile pixels marked").arg(inside).arg(area)));
  }

  void theZoomLevelFollowsTheViewScale() {
    MapView view;
    // 2.5 zoom-15 pixels per screen pixel: zoom 14 (twice as coarse) is the nearer level.
    showAround(view, tiles_.path(), 2.5 * SlippyTileMath::metresPerPixel(kHome.lat_deg, 15));
    QCOMPARE(view.tileLayer().zoomFor(view.transform(), pdm::LocalFrame(kHome)), 14);
    const QImage image = view.grab().toImage();
    QVERIFY(pdm::test::hasColourNear(image, view.toScreen(0, 0) + QPointF(-30, 30), kCoarseGreen, 1, 30));
    QCOMPARE(countColour(image, kMarked, image.rect(), true), 0);
  }

  void missingTilesLeaveThePlainBackground() {
    MapView view;
    // 40 km east of home no tile exists.
    showAround(view, tiles_.path(), 1.3 * SlippyTileMath::metresPerPixel(kHome.lat_deg, 15), {40000, 0});
    const QImage image = view.grab().toImage();
    QCOMPARE(countColour(image, kTileBlue, image.rect(), true), 0);
    QVERIFY(pdm::test::hasColourNear(image, QPointF(450, 350), pdm::gui::MapPainter::kBackground, 3, 3));
  }

  void withoutAFolderTheMapIsTheMetricGrid() {
    MapView view;
    showAround(view, QString(), 1.3 * SlippyTileMath::metresPerPixel(kHome.lat_deg, 15));
    QVERIFY(!view.tileLayer().hasTiles());
    const QImage image = view.grab().toImage();
    pdm::test::keepScreenshot(image, "offline_map_none");
    QCOMPARE(countColour(image, kMarked, image.rect(), true), 0);
    QCOMPARE(countColour(image, kTileBlue, image.rect(), true), 0);
    const QRectF marked = screenRectOf(view, home_tile_.x + 1, home_tile_.y);
    QVERIFY(pdm::test::hasColourNear(image, marked.center(), pdm::gui::MapPainter::kBackground, 3, 3));
    QVERIFY(pdm::test::hasColourNear(image, marked.center(), pdm::gui::MapPainter::kGrid, 60, 3));
  }

  void theTileFolderIsAPersistedSettingTheWindowApplies() {
    pdm::station::StationSettings s;
    s.tile_directory = tiles_.path();
    QTemporaryDir dir;
    {
      QSettings store(dir.filePath("s.ini"), QSettings::IniFormat);
      s.save(store);
    }
    QSettings store(dir.filePath("s.ini"), QSettings::IniFormat);
    QCOMPARE(pdm::station::StationSettings::load(store).tile_directory, tiles_.path());

    pdm::station::SettingsDialog dialog(pdm::station::StationSettings{}, {"exact"});
    auto* edit = dialog.findChild<QLineEdit*>("tileDirectory");
    QVERIFY(edit);
    edit->setText(QStringLiteral("  %1 ").arg(tiles_.path()));
    QCOMPARE(dialog.settings().tile_directory, tiles_.path());

    pdm::station::MainWindow w(pdm::station::MainWindow::Options{.interactive = false});
    w.applySettings(s);
    QCOMPARE(w.mapView()->tileLayer().directory(), tiles_.path());
    QVERIFY(w.mapView()->tileLayer().hasTiles());
  }
};

PDM_WIDGET_TEST_MAIN(OfflineMapTest)
#include "offline_map_test.moc"
