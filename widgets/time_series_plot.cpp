// SPDX-License-Identifier: GPL-3.0-or-later
#include "time_series_plot.h"

#include <qcustomplot.h>

#include <QContextMenuEvent>
#include <QFileDialog>
#include <QMenu>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "marker_label_layout.h"

namespace pdm::gui {
namespace {

struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  [[nodiscard]] bool valid() const { return lo <= hi; }
  [[nodiscard]] QCPRange padded(double share) const {
    double span = hi - lo;
    if (span <= 0.0) span = std::max(1.0, std::abs(hi) * 0.1);
    return QCPRange(lo - share * span, hi + share * span);
  }
};

// A legend item is clipped to its own rectangle, which Qt's font metrics make one or two pixels shorter than
// the glyphs below the baseline: an underscore in a file name vanished. A few pixels under each entry keep
// it.
void padLegendItem(QCPLegend* legend, const QCPAbstractPlottable* plottable) {
  if (QCPPlottableLegendItem* item = legend->itemWithPlottable(plottable))
    item->setMargins(QMargins(0, 0, 0, 3));
}

}  // namespace

TimeSeriesPlot::TimeSeriesPlot(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(plot_);
  setMinimumSize(240, 160);

  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  plot_->setNoAntialiasingOnDrag(true);
  plot_->setBackground(Qt::white);
  // The legend is a row of its own above the plotting area, so it never hides a curve.
  QCPLegend* legend = plot_->legend;
  legend->setVisible(true);
  legend->setFont(QFont(font().family(), 8));
  legend->setBorderPen(Qt::NoPen);
  legend->setBrush(Qt::NoBrush);
  legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
  legend->setWrap(4);
  legend->setColumnSpacing(12);
  legend->setRowSpacing(0);
  legend->setMargins(QMargins(4, 0, 4, 0));
  legend->setIconSize(24, 10);  // a line sample is enough: keeps the legend's one row short
  plot_->axisRect()->insetLayout()->take(legend);
  auto* legend_row = new QCPLayoutGrid;  // [space][legend][space]: compact and centred
  plot_->plotLayout()->insertRow(0);
  plot_->plotLayout()->addElement(0, 0, legend_row);
  plot_->plotLayout()->setRowStretchFactor(0, 0.001);
  plot_->plotLayout()->setRowSpacing(0);
  legend_row->addElement(0, 0, new QCPLayoutElement(plot_));
  legend_row->addElement(0, 1, legend);
  legend_row->addElement(0, 2, new QCPLayoutElement(plot_));
  legend_row->setColumnStretchFactors({1.0, 0.001, 1.0});
  plot_->xAxis2->setVisible(true);
  plot_->xAxis2->setTickLabels(false);
  plot_->yAxis->grid()->setSubGridVisible(false);
  plot_->xAxis->grid()->setPen(QPen(QColor(225, 225, 225)));
  plot_->yAxis->grid()->setPen(QPen(QColor(225, 225, 225)));
  connect(plot_->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), plot_->xAxis2,
          qOverload<const QCPRange&>(&QCPAxis::setRange));
  connect(plot_->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this,
          [this](const QCPRange& r) { emit xRangeChanged(r.lower, r.upper); });
  connect(plot_, &QCustomPlot::mouseDoubleClick, this, [this](QMouseEvent*) { rescale(); });
  // The axis rectangle and ranges of this redraw are known after its layout step, before anything is drawn.
  connect(plot_, &QCustomPlot::afterLayout, this, &TimeSeriesPlot::placeMarkerLabels);
  plot_->setContextMenuPolicy(Qt::CustomContextMenu);
  connect(plot_, &QWidget::customContextMenuRequested, this, &TimeSeriesPlot::showContextMenu);
  setToolTip(tr("Drag to pan, wheel to zoom, double-click to fit"));
}

TimeSeriesPlot::~TimeSeriesPlot() = default;

void TimeSeriesPlot::setTitle(const QString& title) {
  if (title_) {
    title_->setText(title);
  } else if (!title.isEmpty()) {
    plot_->plotLayout()->insertRow(0);
    title_ = new QCPTextElement(plot_, title, QFont(font().family(), 10, QFont::Bold));
    plot_->plotLayout()->addElement(0, 0, title_);
    plot_->plotLayout()->setRowStretchFactor(0, 0.001);
  }
  scheduleReplot();
}

void TimeSeriesPlot::setAxisLabels(const QString& x_label, const QString& y_label, const QString& y2_label) {
  plot_->xAxis->setLabel(x_label);
  plot_->yAxis->setLabel(y_label);
  plot_->yAxis2->setLabel(y2_label);
  scheduleReplot();
}

int TimeSeriesPlot::addSeries(const QString& name, const QVector<double>& x, const QVector<double>& y,
                              const SeriesStyle& style) {
  QCPAxis* value_axis = style.right_axis ? plot_->yAxis2 : plot_->yAxis;
  if (style.right_axis) {
    plot_->yAxis2->setVisible(true);
    plot_->yAxis2->setTickLabels(true);
  }
  QCPGraph* graph = plot_->addGraph(plot_->xAxis, value_axis);
  const int n = static_cast<int>(std::min(x.size(), y.size()));
  graph->setData(x.mid(0, n), y.mid(0, n));
  graph->setName(name);
  QPen pen(style.color, style.width_px);
  if (style.dashed) pen.setStyle(Qt::DashLine);
  if (style.dotted) pen.setStyle(Qt::DotLine);
  graph->setPen(pen);
  if (style.scatter) {
    graph->setLineStyle(QCPGraph::lsNone);
    graph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, style.color, style.color, 5));
  }
  if (!style.error_bars.isEmpty()) {
    auto* bars = new QCPErrorBars(plot_->xAxis, value_axis);
    bars->removeFromLegend();
    bars->setDataPlottable(graph);
    bars->setData(style.error_bars.mid(0, n));
    bars->setPen(QPen(style.color, 1.0));
  }
  if (style.in_legend)
    padLegendItem(plot_->legend, graph);
  else
    graph->removeFromLegend();
  series_.push_back({name, graph, style.right_axis, style.error_bars.mid(0, n)});
  scheduleReplot();
  return static_cast<int>(series_.size()) - 1;
}

void TimeSeriesPlot::addBand(const QVector<double>& x, const QVector<double>& lower,
                             const QVector<double>& upper, const QColor& color, bool right_axis) {
  QCPAxis* value_axis = right_axis ? plot_->yAxis2 : plot_->yAxis;
  const int n = static_cast<int>(std::min({x.size(), lower.size(), upper.size()}));
  auto edge = [&](const QVector<double>& y) {
    QCPGraph* g = plot_->addGraph(plot_->xAxis, value_axis);
    g->setData(x.mid(0, n), y.mid(0, n));
    g->setPen(Qt::NoPen);
    g->removeFromLegend();
    g->setLayer(QStringLiteral("grid"));  // under the series (layer "main"), over the grid lines
    return g;
  };
  QCPGraph* lo = edge(lower);
  QCPGraph* hi = edge(upper);
  QColor fill = color;
  fill.setAlphaF(0.22);
  hi->setBrush(fill);
  hi->setChannelFillGraph(lo);
  bands_.push_back({lo, hi, right_axis});
  scheduleReplot();
}

void TimeSeriesPlot::addLegendEntry(const QString& name, const SeriesStyle& style) {
  QCPGraph* g = plot_->addGraph();
  g->setName(name);
  QPen pen(style.color, style.width_px);
  if (style.dashed) pen.setStyle(Qt::DashLine);
  if (style.dotted) pen.setStyle(Qt::DotLine);
  g->setPen(pen);
  padLegendItem(plot_->legend, g);
  legend_only_.push_back(g);
  scheduleReplot();
}

void TimeSeriesPlot::setLegendColumns(int columns) {
  plot_->legend->setWrap(std::max(1, columns));
  plot_->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);  // re-lays out the entries already there
  scheduleReplot();
}

QStringList TimeSeriesPlot::legendNames() const {
  QStringList names;
  for (int i = 0; i < plot_->legend->itemCount(); ++i)
    if (auto* item = qobject_cast<QCPPlottableLegendItem*>(plot_->legend->item(i)))
      names << item->plottable()->name();
  return names;
}

QRect TimeSeriesPlot::legendRect() const {
  if (!plot_->legend->visible() || plot_->legend->itemCount() == 0) return {};
  return plot_->legend->outerRect().translated(plot_->pos());
}

QRect TimeSeriesPlot::plotAreaRect() const {
  return plot_->axisRect()->rect().translated(plot_->pos());
}

void TimeSeriesPlot::clearSeries() {
  plot_->clearPlottables();
  series_.clear();
  bands_.clear();
  legend_only_.clear();
  plot_->yAxis2->setVisible(false);
  scheduleReplot();
}

void TimeSeriesPlot::setLimitLine(double y, const QString& label, const QColor& color) {
  clearLimitLine();
  auto* line = new QCPItemStraightLine(plot_);
  line->point1->setCoords(0.0, y);
  line->point2->setCoords(1.0, y);
  line->setPen(QPen(color, 1.6, Qt::DashLine));
  limit_items_.push_back(line);
  if (!label.isEmpty()) {
    auto* text = new QCPItemText(plot_);
    text->position->setTypeX(QCPItemPosition::ptAxisRectRatio);
    text->position->setTypeY(QCPItemPosition::ptPlotCoords);
    text->position->setCoords(0.01, y);
    // Below the line: the top of the plot carries the marker labels.
    text->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
    text->setText(label);
    text->setColor(color);
    text->setFont(QFont(font().family(), 8));
    limit_items_.push_back(text);
  }
  limit_y_ = y;
  scheduleReplot();
}

void TimeSeriesPlot::clearLimitLine() {
  for (QCPAbstractItem* item : limit_items_) plot_->removeItem(item);
  limit_items_.clear();
  limit_y_.reset();
  scheduleReplot();
}

void TimeSeriesPlot::addVerticalMarker(double x, const QString& label, const QColor& color) {
  auto* line = new QCPItemStraightLine(plot_);
  line->point1->setCoords(x, 0.0);
  line->point2->setCoords(x, 1.0);
  line->setPen(QPen(color, 1.0, Qt::DotLine));
  QCPItemText* text = nullptr;
  if (!label.isEmpty()) {
    text = new QCPItemText(plot_);
    // Placed in pixels by placeMarkerLabels() once the layout of each redraw is known.
    text->position->setType(QCPItemPosition::ptAbsolute);
    text->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
    text->setText(label);
    text->setColor(color.darker(130));
    text->setFont(QFont(font().family(), 7));
    text->setPadding(QMargins(1, 0, 1, 0));
    text->setClipToAxisRect(true);
  }
  markers_.push_back({x, label, color, line, text});
  scheduleReplot();
}

void TimeSeriesPlot::clearMarkers() {
  for (const Marker& m : markers_) {
    plot_->removeItem(m.line);
    if (m.text) plot_->removeItem(m.text);
  }
  markers_.clear();
  scheduleReplot();
}

void TimeSeriesPlot::placeMarkerLabels() {
  const QRectF area = plot_->axisRect()->rect();
  QVector<double> xs;
  QVector<QSizeF> sizes;
  for (const Marker& m : markers_) {
    xs << plot_->xAxis->coordToPixel(m.x);
    sizes << (m.text ? QSizeF(QFontMetricsF(m.text->font()).horizontalAdvance(m.label) + 2.0,
                              QFontMetricsF(m.text->font()).height())
                     : QSizeF());
  }
  const QVector<QRectF> boxes = layOutMarkerLabels(area, xs, sizes);
  for (int i = 0; i < markers_.size(); ++i)
    if (markers_[i].text) markers_[i].text->position->setCoords(boxes[i].topLeft());
}

QVector<double> TimeSeriesPlot::markerPositions() const {
  QVector<double> out;
  for (const Marker& m : markers_) out << m.x;
  return out;
}

QVector<QColor> TimeSeriesPlot::markerColors() const {
  QVector<QColor> out;
  for (const Marker& m : markers_) out << m.color;
  return out;
}

QStringList TimeSeriesPlot::markerLabels() const {
  QStringList out;
  for (const Marker& m : markers_) out << m.label;
  return out;
}

QVector<QRectF> TimeSeriesPlot::markerLabelRects() const {
  QVector<QRectF> out;
  for (const Marker& m : markers_) {
    if (!m.text) {
      out << QRectF();
      continue;
    }
    const QPointF tl = m.text->position->pixelPosition();
    const QSizeF size(QFontMetricsF(m.text->font()).horizontalAdvance(m.label) + 2.0,
                      QFontMetricsF(m.text->font()).height());
    out << QRectF(tl, size).translated(plot_->pos());
  }
  return out;
}

void TimeSeriesPlot::clear() {
  clearSeries();
  clearMarkers();
  clearLimitLine();
}

void TimeSeriesPlot::setXRange(double lower, double upper) {
  if (plot_->xAxis->range().lower == lower && plot_->xAxis->range().upper == upper) return;
  plot_->xAxis->setRange(lower, upper);
  scheduleReplot();
}

void TimeSeriesPlot::setYRange(double lower, double upper) {
  plot_->yAxis->setRange(lower, upper);
  scheduleReplot();
}

void TimeSeriesPlot::setY2Range(double lower, double upper) {
  plot_->yAxis2->setRange(lower, upper);
  scheduleReplot();
}

void TimeSeriesPlot::rescale() {
  Extent x, y, y2;
  for (const Series& s : series_) {
    Extent& values = s.right_axis ? y2 : y;
    int i = 0;
    for (auto it = s.graph->data()->constBegin(); it != s.graph->data()->constEnd(); ++it, ++i) {
      x.add(it->key);
      const double e = i < s.errors.size() ? std::abs(s.errors[i]) : 0.0;
      values.add(it->value - e);
      values.add(it->value + e);
    }
  }
  for (const Band& b : bands_) {
    Extent& values = b.right_axis ? y2 : y;
    for (const QCPGraph* g : {b.lower, b.upper})
      for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) {
        x.add(it->key);
        values.add(it->value);
      }
  }
  if (limit_y_) y.add(*limit_y_);
  if (x.valid()) plot_->xAxis->setRange(x.padded(0.01));
  if (y.valid()) {
    QCPRange range = y.padded(0.06);
    // Room above the limit line for its label.
    if (limit_y_) range.upper = std::max(range.upper, *limit_y_ + 0.12 * (range.upper - range.lower));
    plot_->yAxis->setRange(range);
  }
  if (y2.valid()) plot_->yAxis2->setRange(y2.padded(0.06));
  scheduleReplot();
}

void TimeSeriesPlot::setLegendVisible(bool visible) {
  plot_->legend->setVisible(visible);
  scheduleReplot();
}

void TimeSeriesPlot::setSideMargins(int left_px, int right_px) {
  QCPAxisRect* rect = plot_->axisRect();
  if (left_px < 0 || right_px < 0) {
    rect->setAutoMargins(QCP::msAll);
  } else {
    rect->setAutoMargins(QCP::msTop | QCP::msBottom);
    const QMargins m = rect->margins();
    rect->setMargins(QMargins(left_px, m.top(), right_px, m.bottom()));
  }
  scheduleReplot();
}

void TimeSeriesPlot::replotNow() {
  replot_pending_ = false;
  plot_->replot(QCustomPlot::rpImmediateRefresh);
}

int TimeSeriesPlot::seriesCount() const {
  return static_cast<int>(series_.size());
}

QStringList TimeSeriesPlot::seriesNames() const {
  QStringList names;
  for (const Series& s : series_) names << s.name;
  return names;
}

int TimeSeriesPlot::seriesPointCount(const QString& name) const {
  for (const Series& s : series_)
    if (s.name == name) return s.graph->dataCount();
  return -1;
}

QPointF TimeSeriesPlot::toPixel(double x, double y, bool right_axis) const {
  const QCPAxis* value_axis = right_axis ? plot_->yAxis2 : plot_->yAxis;
  return plot_->mapTo(this, QPointF(plot_->xAxis->coordToPixel(x), value_axis->coordToPixel(y)).toPoint());
}

QImage TimeSeriesPlot::renderToImage(QSize size) {
  replot_pending_ = false;
  return plot_->toPixmap(size.width(), size.height()).toImage();
}

bool TimeSeriesPlot::savePng(const QString& path, int width, int height) {
  return plot_->savePng(path, width, height);
}

bool TimeSeriesPlot::savePdf(const QString& path, int width, int height) {
  return plot_->savePdf(path, width, height);
}

QString TimeSeriesPlot::libraryVersion() {
  return QStringLiteral(QCUSTOMPLOT_VERSION_STR);
}

void TimeSeriesPlot::scheduleReplot() {
  // Coalesce the many small changes of one update into one redraw (PlotJuggler's habit).
  if (replot_pending_) return;
  replot_pending_ = true;
  QTimer::singleShot(0, this, [this] {
    if (replot_pending_) replotNow();
  });
}

void TimeSeriesPlot::showContextMenu(const QPoint& pos) {
  QMenu menu(this);
  menu.addAction(tr("Fit to data"), this, &TimeSeriesPlot::rescale);
  menu.addAction(tr("Show legend"), this, [this](bool on) { setLegendVisible(on); })->setCheckable(true);
  menu.actions().last()->setChecked(plot_->legend->visible());
  menu.addSeparator();
  menu.addAction(tr("Save as PNG..."), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save plot"), {}, tr("PNG images (*.png)"));
    if (!path.isEmpty()) savePng(path, plot_->width(), plot_->height());
  });
  menu.addAction(tr("Save as PDF..."), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save plot"), {}, tr("PDF files (*.pdf)"));
    if (!path.isEmpty()) savePdf(path, plot_->width(), plot_->height());
  });
  menu.exec(plot_->mapToGlobal(pos));
}

}  // namespace pdm::gui
