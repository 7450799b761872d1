// SPDX-License-Identifier: GPL-3.0-or-later
// Slippy-tile maths against the standard OpenStreetMap formulas: z = 0 is one tile, known tile numbers,
// corners that invert the forward mapping, ground resolution, and the zoom chosen for a screen scale.
#include <QTest>
#include <cmath>
#include <numbers>

#include "slippy_tile_math.h"

using pdm::gui::SlippyTileMath;
using pdm::gui::TileId;

namespace {

// The formula of the OpenStreetMap wiki ("Slippy map tilenames"), written out independently here.
TileId wikiTile(double lat_deg, double lon_deg, int z) {
  const double n = std::pow(2.0, z), lat = lat_deg * std::numbers::pi / 180.0;
  return {z, static_cast<int>(std::floor((lon_deg + 180.0) / 360.0 * n)),
          static_cast<int>(std::floor(
              (1.0 - std::log(std::tan(lat) + 1.0 / std::cos(lat)) / std::numbers::pi) / 2.0 * n))};
}

}  // namespace

class SlippyTileMathTest : public QObject {
  Q_OBJECT

 private slots:
  void zoomZeroIsOneTileForTheWholeWorld() {
    for (const auto& [lat, lon] : {std::pair{0.0, 0.0}, {84.9, -179.9}, {-84.9, 179.9}, {37.086, -76.381}})
      QCOMPARE(SlippyTileMath::tileAt(lat, lon, 0), (TileId{0, 0, 0}));
  }

  void knownTileNumbers() {
    // Zurich and Sydney, numbers computed with the wiki formula once and written down.
    QCOMPARE(SlippyTileMath::tileAt(47.3769, 8.5417, 15), (TileId{15, 17161, 11474}));
    QCOMPARE(SlippyTileMath::tileAt(-33.8568, 151.2153, 10), (TileId{10, 942, 614}));
    // Zoom 1: the four quadrants around (0, 0).
    QCOMPARE(SlippyTileMath::tileAt(10.0, -10.0, 1), (TileId{1, 0, 0}));
    QCOMPARE(SlippyTileMath::tileAt(-10.0, 10.0, 1), (TileId{1, 1, 1}));
  }

  void tilesAtZoom15MatchTheStandardFormula() {
    for (const auto& [lat, lon] :
         {std::pair{37.0860, -76.3810}, {51.4779, -0.0015}, {-45.87, 170.5}, {64.13, -21.9}})
      QCOMPARE(SlippyTileMath::tileAt(lat, lon, 15), wikiTile(lat, lon, 15));
  }

  void cornersInvertTheForwardMapping() {
    const auto nw = SlippyTileMath::latLonAt(9431, 12744, 15);
    const auto c = SlippyTileMath::coordinate(nw.lat_deg, nw.lon_deg, 15);
    QVERIFY(std::abs(c.x - 9431) < 1e-9 && std::abs(c.y - 12744) < 1e-9);
    // The edges of the Mercator square.
    const auto top = SlippyTileMath::latLonAt(0, 0, 3);
    QVERIFY(std::abs(top.lat_deg - SlippyTileMath::kMaxLatitudeDeg) < 1e-9);
    QVERIFY(std::abs(top.lon_deg + 180.0) < 1e-12);
    QVERIFY(std::abs(SlippyTileMath::latLonAt(4, 4, 3).lat_deg) < 1e-12);  // the equator halves it
  }

  void pointsOutsideTheSquareAreClamped() {
    QCOMPARE(SlippyTileMath::tileAt(89.9, 0.0, 4).y, 0);
    QCOMPARE(SlippyTileMath::tileAt(-89.9, 0.0, 4).y, 15);
    QCOMPARE(SlippyTileMath::tileAt(0.0, 180.0, 4).x, 15);
  }

  void groundResolutionHalvesPerZoomAndShrinksWithLatitude() {
    // 156543.03 m per pixel at zoom 0 on the equator (the well-known Web Mercator value).
    QVERIFY(std::abs(SlippyTileMath::metresPerPixel(0.0, 0) - 156543.034) < 0.01);
    QVERIFY(std::abs(SlippyTileMath::metresPerPixel(0.0, 10) * 1024 - 156543.034) < 0.01);
    QVERIFY(std::abs(SlippyTileMath::metresPerPixel(60.0, 5) - SlippyTileMath::metresPerPixel(0.0, 5) / 2) <
            1e-6);
  }

  void theZoomWhoseTilePixelIsClosestToTheScreenPixelIsChosen() {
    const double lat = 37.086;
    const std::vector<int> all{10, 11, 12, 13, 14, 15, 16};
    for (int z : {11, 13, 15})
      QCOMPARE(SlippyTileMath::bestZoom(SlippyTileMath::metresPerPixel(lat, z) * 1.3, lat, all), z);
    // 1.6 times a zoom-13 pixel is nearer (by ratio) to zoom 12's pixel, twice as large.
    QCOMPARE(SlippyTileMath::bestZoom(SlippyTileMath::metresPerPixel(lat, 13) * 1.6, lat, all), 12);
    // Clamped to the levels present.
    QCOMPARE(SlippyTileMath::bestZoom(SlippyTileMath::metresPerPixel(lat, 19), lat, all), 16);
    QCOMPARE(SlippyTileMath::bestZoom(SlippyTileMath::metresPerPixel(lat, 3), lat, all), 10);
    QCOMPARE(SlippyTileMath::bestZoom(SlippyTileMath::metresPerPixel(lat, 14), lat, {12, 17}), 12);
    QCOMPARE(SlippyTileMath::bestZoom(1.0, lat, {}), -1);
  }
};

QTEST_APPLESS_MAIN(SlippyTileMathTest)
#include "slippy_tile_math_test.moc"
