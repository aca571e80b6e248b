#include "Widgets.hpp"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <cmath>

#include "types/FieldGeometry.hpp"

namespace offnao::tool {

namespace {
QColor rgb(std::uint32_t c) { return QColor((c >> 16) & 0xFF, (c >> 8) & 0xFF, c & 0xFF); }
// Field view colours. The robot marker is the one pure magenta in the picture (the screenshot
// test finds its centre), the ball the one pure orange.
constexpr std::uint32_t kCarpetRgb = 0x1E7A28, kRobotRgb = 0xFF00FF, kFieldBallRgb = 0xFF8000;
constexpr std::uint32_t kTeamBallRgb = 0xFFC060, kEllipseRgb = 0xFFFF00, kHeadingRgb = 0x000000;
constexpr std::uint32_t kTeammateRgb = 0x7878FF, kTeammateDownRgb = 0x3C3C80, kTeammateBallRgb = 0x00C8C8;
}  // namespace

std::uint32_t classRgb(vision::Colour c) {
  switch (c) {
    case vision::Green: return 0x00A000;
    case vision::White: return 0xFFFFFF;
    case vision::Orange: return 0xFF8000;
    case vision::Yellow: return 0xFFFF00;
    case vision::Blue: return 0x0040FF;
    case vision::Red: return 0xFF2060;
    case vision::Black: return 0x202020;
    case vision::Background: return 0x804080;
    default: return 0x606060;
  }
}

QImage renderImage(const recording::CameraRecord* f, const std::vector<Shape>& shapes, const vision::ColourTable* table) {
  if (!f || f->width <= 0 || f->height <= 0) {
    QImage empty(320, 240, QImage::Format_RGB888);
    empty.fill(Qt::black);
    return empty;
  }
  QImage im(f->width, f->height, QImage::Format_RGB888);
  const std::vector<std::uint8_t> px = yuyvToRgb(f->yuyv, f->width, f->height);
  for (int v = 0; v < f->height; ++v) {
    std::uint8_t* row = im.scanLine(v);
    const std::uint8_t* src = px.data() + static_cast<std::size_t>(v) * static_cast<std::size_t>(f->width) * 3;
    if (!table) {
      std::copy(src, src + 3 * f->width, row);
      continue;
    }
    for (int u = 0; u < f->width; ++u) {
      const std::size_t w = (static_cast<std::size_t>(v) * static_cast<std::size_t>(f->width) + static_cast<std::size_t>(u & ~1)) * 2;
      const vision::Colour c = table->classify(f->yuyv[w + (u & 1) * 2], f->yuyv[w + 1], f->yuyv[w + 3]);
      const std::uint32_t k = c == vision::Unclassified ? 0 : classRgb(c);
      if (c == vision::Unclassified) {
        std::copy(src + 3 * u, src + 3 * u + 3, row + 3 * u);  // the raw pixel, to see what is left to train
      } else {
        row[3 * u] = static_cast<std::uint8_t>(k >> 16);
        row[3 * u + 1] = static_cast<std::uint8_t>(k >> 8);
        row[3 * u + 2] = static_cast<std::uint8_t>(k);
      }
    }
  }
  QPainter p(&im);
  for (const Shape& s : shapes) {
    p.setPen(QPen(rgb(s.rgb), s.kind == Shape::Dot ? 4 : 2));
    p.setBrush(Qt::NoBrush);
    switch (s.kind) {
      case Shape::Circle: p.drawEllipse(QPointF(s.x1, s.y1), s.x2, s.x2); break;
      case Shape::Box: p.drawRect(QRectF(QPointF(s.x1, s.y1), QPointF(s.x2, s.y2))); break;
      case Shape::Line: p.drawLine(QPointF(s.x1, s.y1), QPointF(s.x2, s.y2)); break;
      case Shape::Dot: p.drawPoint(QPointF(s.x1, s.y1)); break;
    }
  }
  return im;
}

QImage renderField(const FieldScene* scene, int width, int height) {
  QImage im(width, height, QImage::Format_RGB888);
  im.fill(rgb(kCarpetRgb));
  const FieldTransform t(width, height);
  const auto pt = [&](float x, float y) {
    const PixelF q = t.toPixel(x, y);
    return QPointF(q.x, q.y);
  };
  QPainter p(&im);
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(QPen(Qt::white, std::max(1.0f, field::LINE_WIDTH * t.scale())));
  for (const auto& l : field::lineSegments()) p.drawLine(pt(l.x1, l.y1), pt(l.x2, l.y2));
  const float r = field::CENTER_CIRCLE_RADIUS * t.scale();
  p.drawEllipse(pt(0, 0), r, r);
  for (int i = 0; i < 4; ++i) {
    const auto g = field::goalPosts()[static_cast<std::size_t>(i)];
    // Grey: which goal is which colour changes with the ends at half time (the GameController says).
    p.setBrush(i < 2 ? QColor(200, 200, 200) : QColor(150, 150, 150));
    p.setPen(Qt::NoPen);
    const float pr = std::max(2.0f, field::GOAL_POST_DIAMETER / 2 * t.scale());
    p.drawEllipse(pt(g.x, g.y), pr, pr);
  }
  if (!scene) return im;
  const float robotR = 150 * t.scale();  // a Nao's footprint, about 300 mm across
  for (const auto& o : scene->obstacles) {
    p.setPen(QPen(o.type == loc::ObstacleType::Red ? QColor(255, 40, 40)
                  : o.type == loc::ObstacleType::Blue ? QColor(40, 80, 255) : QColor(60, 60, 60), 2));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(pt(o.x, o.y), o.radius * t.scale(), o.radius * t.scale());
  }
  // Team-mates (§3.4.2, what their packets said): a marker of their own colour (a penalised or
  // fallen one darker) with its heading, its player number beside it, and the ball it reports as
  // a cyan ring; drawn without antialiasing, so the tests find the pure colours.
  for (const auto& m : scene->teammates) {
    p.save();
    p.setRenderHint(QPainter::Antialiasing, false);
    const QColor c = rgb(m.penalised || m.fallen ? kTeammateDownRgb : kTeammateRgb);
    if (m.ballValid) {
      p.setPen(QPen(rgb(kTeammateBallRgb), 2));
      p.setBrush(Qt::NoBrush);
      p.drawEllipse(pt(m.ballX, m.ballY), 60 * t.scale(), 60 * t.scale());
    }
    p.setPen(Qt::NoPen);
    p.setBrush(c);
    p.drawEllipse(pt(m.x, m.y), robotR, robotR);
    const float mc = std::cos(m.theta), ms = std::sin(m.theta);
    p.setPen(QPen(rgb(kHeadingRgb), 3));
    p.drawLine(pt(m.x + 160 * mc, m.y + 160 * ms), pt(m.x + 450 * mc, m.y + 450 * ms));
    p.setPen(Qt::white);
    p.drawText(pt(m.x + 180, m.y + 180), QString::number(m.player) + (m.penalised ? " pen" : m.fallen ? " fallen" : ""));
    p.restore();
  }
  // The pose's uncertainty (2 sigma), then the robot on top.
  p.save();
  p.translate(pt(scene->pose.x, scene->pose.y));
  p.rotate(FieldTransform::screenDegrees(scene->poseEllipse.angleRad));
  p.setPen(QPen(rgb(kEllipseRgb), 2));
  p.setBrush(Qt::NoBrush);
  p.drawEllipse(QPointF(0, 0), std::max(1.0f, scene->poseEllipse.semiMajor * t.scale()),
                std::max(1.0f, scene->poseEllipse.semiMinor * t.scale()));
  p.restore();
  p.setRenderHint(QPainter::Antialiasing, false);  // pure colours for the markers the tests find
  p.setPen(Qt::NoPen);
  p.setBrush(rgb(kRobotRgb));
  p.drawEllipse(pt(scene->pose.x, scene->pose.y), robotR, robotR);
  // The heading as a line from the marker's edge outward (not across the marker: its centre stays
  // the marker's centre of mass).
  const float c = std::cos(scene->pose.theta), s = std::sin(scene->pose.theta);
  p.setPen(QPen(rgb(kHeadingRgb), 3));
  p.drawLine(pt(scene->pose.x + 160 * c, scene->pose.y + 160 * s), pt(scene->pose.x + 450 * c, scene->pose.y + 450 * s));
  if (scene->teamBallValid) {
    p.setPen(QPen(rgb(kTeamBallRgb), 2));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(pt(scene->teamBallX, scene->teamBallY), 80 * t.scale(), 80 * t.scale());
  }
  if (scene->ballValid) {
    p.setPen(Qt::NoPen);
    p.setBrush(rgb(kFieldBallRgb));
    const float br = std::max(3.0f, 2 * field::BALL_RADIUS * t.scale());
    p.drawEllipse(pt(scene->ballX, scene->ballY), br, br);
  }
  return im;
}

// --- ImageWidget ---

ImageWidget::ImageWidget(QWidget* parent) : QWidget(parent) {
  setMinimumSize(320, 240);
  image_ = renderImage(nullptr, {});
}

void ImageWidget::show(const recording::CameraRecord* frame, std::vector<Shape> shapes, const vision::ColourTable* table) {
  image_ = renderImage(frame, shapes, table);
  update();
}

QRectF ImageWidget::target() const {
  const double s = std::min(static_cast<double>(width()) / image_.width(), static_cast<double>(height()) / image_.height());
  const double w = image_.width() * s, h = image_.height() * s;
  return QRectF((width() - w) / 2, (height() - h) / 2, w, h);
}

QPointF ImageWidget::toImage(QPointF w) const {
  const QRectF r = target();
  return QPointF((w.x() - r.left()) * image_.width() / r.width(), (w.y() - r.top()) * image_.height() / r.height());
}

void ImageWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), Qt::black);
  p.drawImage(target(), image_);
  if (dragFrom_ && dragTo_) {
    p.setPen(QPen(Qt::yellow, 1, Qt::DashLine));
    p.drawRect(QRectF(*dragFrom_, *dragTo_));
  }
}

void ImageWidget::mousePressEvent(QMouseEvent* e) { dragFrom_ = dragTo_ = e->localPos(); }
void ImageWidget::mouseMoveEvent(QMouseEvent* e) {
  if (dragFrom_) {
    dragTo_ = e->localPos();
    update();
  }
}
void ImageWidget::mouseReleaseEvent(QMouseEvent* e) {
  if (dragFrom_ && onRect) {
    const QPointF a = toImage(*dragFrom_), b = toImage(e->localPos());
    onRect(static_cast<int>(a.x()), static_cast<int>(a.y()), static_cast<int>(b.x()), static_cast<int>(b.y()));
  }
  dragFrom_.reset();
  dragTo_.reset();
  update();
}

// --- FieldWidget ---

FieldWidget::FieldWidget(QWidget* parent) : QWidget(parent) { setMinimumSize(370, 260); }
void FieldWidget::show(std::optional<FieldScene> scene) {
  scene_ = std::move(scene);
  update();
}
void FieldWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.drawImage(0, 0, renderField(scene_ ? &*scene_ : nullptr, width(), height()));
}

// --- PlotWidget ---

PlotWidget::PlotWidget(QWidget* parent) : QWidget(parent) { setMinimumSize(400, 400); }
void PlotWidget::show(const std::vector<PlotGroup>* groups) {
  groups_ = groups;
  update();
}
void PlotWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(250, 250, 250));
  if (!groups_ || groups_->empty()) return;
  static const QColor colours[] = {QColor(200, 0, 0), QColor(0, 140, 0), QColor(0, 0, 220)};
  const int n = static_cast<int>(groups_->size());
  const double h = static_cast<double>(height()) / n;
  for (int g = 0; g < n; ++g) {
    const PlotGroup& group = (*groups_)[static_cast<std::size_t>(g)];
    const QRectF box(50, g * h + 18, width() - 60, h - 26);
    p.setPen(QColor(180, 180, 180));
    p.drawRect(box);
    float lo = 0, hi = 0;
    bool any = false;
    for (const auto& b : group.buffers)
      if (b.size()) {
        lo = any ? std::min(lo, b.min()) : b.min();
        hi = any ? std::max(hi, b.max()) : b.max();
        any = true;
      }
    if (hi - lo < 1e-3f) hi = lo + 1e-3f;
    p.setPen(Qt::black);
    QString title = QString::fromStdString(group.title + " (" + group.unit + ")");
    for (std::size_t k = 0; k < group.names.size(); ++k) {
      title += "  ";
      title += QString::fromStdString(group.names[k]);
      if (group.buffers[k].size())
        title += QString("=%1").arg(static_cast<double>(group.buffers[k].value(group.buffers[k].size() - 1)), 0, 'g', 4);
    }
    p.drawText(QPointF(50, g * h + 14), title);
    p.drawText(QPointF(2, box.top() + 10), QString::number(static_cast<double>(hi), 'g', 3));
    p.drawText(QPointF(2, box.bottom()), QString::number(static_cast<double>(lo), 'g', 3));
    for (std::size_t k = 0; k < group.buffers.size(); ++k) {
      const PlotBuffer& b = group.buffers[k];
      if (b.size() < 2) continue;
      QPainterPath path;
      for (std::size_t i = 0; i < b.size(); ++i) {
        const double x = box.left() + box.width() * static_cast<double>(i) / static_cast<double>(b.capacity() - 1);
        const double y = box.bottom() - box.height() * static_cast<double>((b.value(i) - lo) / (hi - lo));
        if (i == 0) path.moveTo(x, y);
        else path.lineTo(x, y);
      }
      p.setPen(QPen(colours[k % 3], 1.5));
      p.drawPath(path);
    }
  }
}

// --- CloudWidget ---

CloudWidget::CloudWidget(QWidget* parent) : QWidget(parent) { setMinimumSize(300, 300); }
void CloudWidget::show(std::vector<CloudPoint> points) {
  points_ = std::move(points);
  update();
}
void CloudWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(90, 90, 90));
  const double side = std::min(width(), height());
  for (const CloudPoint& c : points_) {
    p.setPen(QPen(rgb(classRgb(c.colour)), 2));
    p.drawPoint(QPointF((width() - side) / 2 + c.x * side, (height() + side) / 2 - c.y * side));
  }
  p.setPen(Qt::white);
  p.drawText(QPointF(4, 14), "YUV cloud of the table's classes (drag to turn)");
}
void CloudWidget::mousePressEvent(QMouseEvent* e) { last_ = e->localPos(); }
void CloudWidget::mouseMoveEvent(QMouseEvent* e) {
  const QPointF d = e->localPos() - last_;
  last_ = e->localPos();
  if (onTurn) onTurn(static_cast<float>(d.x() * 0.01), static_cast<float>(d.y() * 0.01));
}

}  // namespace offnao::tool
