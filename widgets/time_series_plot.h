// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A plot of named series against time (or any x): overlays, shaded bands under them (a percentile range),
// vertical markers (waypoint arrivals), one horizontal limit line (the 70 C housing limit), zoom/pan,
// PNG/PDF export and offscreen rendering. The legend is a row above the plotting area, never over the data;
// besides the series it can hold key-only entries (a line style, a route's colour) so that many overlaid
// series share a short legend. The only class that includes QCustomPlot, behind a generic API, so `pdm
// bench` can draw its figures with it too. Owns its plot data (copies of the vectors given). GUI thread
// only; needs a QApplication, no screen.
#include <QColor>
#include <QImage>
#include <QPointF>
#include <QRectF>
#include <QSize>
#include <QString>
#include <QStringList>
#include <QVector>
#include <QWidget>
#include <optional>

class QCustomPlot;
class QCPGraph;
class QCPAbstractItem;
class QCPTextElement;
class QCPItemText;

namespace pdm::gui {

struct SeriesStyle {
  QColor color = QColor(31, 119, 180);
  bool dashed = false;
  bool dotted = false;
  bool scatter = false;  // points only, no connecting line
  double width_px = 1.6;
  bool right_axis = false;     // plotted against the right-hand y axis
  QVector<double> error_bars;  // symmetric half-widths, one per point; empty: none
  bool in_legend = true;
};

class TimeSeriesPlot : public QWidget {
  Q_OBJECT

 public:
  explicit TimeSeriesPlot(QWidget* parent = nullptr);
  ~TimeSeriesPlot() override;

  void setTitle(const QString& title);
  void setAxisLabels(const QString& x_label, const QString& y_label, const QString& y2_label = {});
  // Adds a series (x and y of equal length; extra points of the longer are ignored). Returns its index.
  int addSeries(const QString& name, const QVector<double>& x, const QVector<double>& y,
                const SeriesStyle& style = {});
  // A shaded band between `lower` and `upper` (e.g. the 5-95 % range of a prediction), drawn under every
  // series, not in the legend; `color` is used translucent. Counts for rescale(), not as a series.
  void addBand(const QVector<double>& x, const QVector<double>& lower, const QVector<double>& upper,
               const QColor& color, bool right_axis = false);
  // A legend entry that stands for no data of its own: the line style of a quantity, or a route's colour.
  void addLegendEntry(const QString& name, const SeriesStyle& style);
  // Entries per legend row before it wraps.
  void setLegendColumns(int columns);
  // Removes the series, the bands and the key-only legend entries.
  void clearSeries();
  // A horizontal line across the plot at `y` on the left axis.
  void setLimitLine(double y, const QString& label, const QColor& color = QColor(214, 39, 40));
  void clearLimitLine();
  // A vertical line at `x` with an optional label near its top; the labels of all markers are laid out at
  // each redraw so that none covers another or crosses a marker line (marker_label_layout.h).
  void addVerticalMarker(double x, const QString& label = {}, const QColor& color = QColor(120, 120, 120));
  void clearMarkers();
  // Removes everything (series, markers, limit line); keeps title and labels.
  void clear();

  void setXRange(double lower, double upper);
  void setYRange(double lower, double upper);
  void setY2Range(double lower, double upper);
  // Fits the axes to the data (and the limit line), with a small margin.
  void rescale();
  void setLegendVisible(bool visible);
  // Fixed left and right margins of the plotting area (pixels), so that stacked plots line up their time
  // axes; negative values restore automatic margins.
  void setSideMargins(int left_px, int right_px);
  // Redraws now (normally coalesced to the next event-loop turn).
  void replotNow();

  // What is shown, for tests and callers that draw figures.
  [[nodiscard]] int seriesCount() const;
  [[nodiscard]] QStringList seriesNames() const;
  [[nodiscard]] int seriesPointCount(const QString& name) const;  // -1: no such series
  [[nodiscard]] int bandCount() const { return static_cast<int>(bands_.size()); }
  [[nodiscard]] QStringList legendNames() const;  // in legend order, series and key-only entries
  // Widget pixels of the legend and of the plotting area (after replotNow()); empty when hidden.
  [[nodiscard]] QRect legendRect() const;
  [[nodiscard]] QRect plotAreaRect() const;
  [[nodiscard]] std::optional<double> limitLine() const { return limit_y_; }
  [[nodiscard]] QVector<double> markerPositions() const;
  [[nodiscard]] QVector<QColor> markerColors() const;
  [[nodiscard]] QStringList markerLabels() const;
  // Widget pixels of each marker's label after the last redraw (empty for an unlabelled marker).
  [[nodiscard]] QVector<QRectF> markerLabelRects() const;
  // Pixel position of a data point in the widget at its current size (after replotNow()).
  [[nodiscard]] QPointF toPixel(double x, double y, bool right_axis = false) const;

  // Renders at `size` without a screen (the offscreen platform is enough).
  [[nodiscard]] QImage renderToImage(QSize size);
  bool savePng(const QString& path, int width, int height);
  bool savePdf(const QString& path, int width, int height);

  [[nodiscard]] static QString libraryVersion();  // QCustomPlot's

 signals:
  // The visible time range changed (pan, zoom, rescale): lets several plots share one time axis.
  void xRangeChanged(double lower, double upper);

 private:
  void scheduleReplot();
  void showContextMenu(const QPoint& pos);
  void placeMarkerLabels();

  QCustomPlot* plot_;                // child widget, owned by Qt parenting
  QCPTextElement* title_ = nullptr;  // owned by the plot's layout
  struct Series {
    QString name;
    QCPGraph* graph;
    bool right_axis;
    QVector<double> errors;
  };
  QVector<Series> series_;
  struct Band {
    QCPGraph* lower;
    QCPGraph* upper;
    bool right_axis;
  };
  QVector<Band> bands_;
  QVector<QCPGraph*> legend_only_;
  struct Marker {
    double x;
    QString label;
    QColor color;
    QCPAbstractItem* line;
    QCPItemText* text;  // null without a label
  };
  QVector<Marker> markers_;
  QVector<QCPAbstractItem*> limit_items_;
  std::optional<double> limit_y_;
  bool replot_pending_ = false;
};

}  // namespace pdm::gui
