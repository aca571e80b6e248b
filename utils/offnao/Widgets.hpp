// Off-Nao's drawing widgets: they paint what the plain classes (Overlay, FieldView, PlotBuffer,
// Calibration) computed and hold no logic of their own. The render functions draw at a fixed
// size so the screenshot tests compare pixels with the recording.
#pragma once

#include <QImage>
#include <QWidget>
#include <functional>
#include <optional>
#include <vector>

#include "Calibration.hpp"
#include "FieldView.hpp"
#include "Overlay.hpp"
#include "PlotBuffer.hpp"

namespace offnao::tool {

// A camera frame at its own size with shapes on it; `table`: each pixel in its class's colour.
QImage renderImage(const recording::CameraRecord* frame, const std::vector<Shape>& shapes,
                   const vision::ColourTable* table = nullptr);
// The field at width x height (FieldTransform(width, height) maps it).
QImage renderField(const FieldScene* scene, int width, int height);
std::uint32_t classRgb(vision::Colour c);

class ImageWidget : public QWidget {
 public:
  explicit ImageWidget(QWidget* parent = nullptr);
  void show(const recording::CameraRecord* frame, std::vector<Shape> shapes, const vision::ColourTable* table = nullptr);
  const QImage& image() const { return image_; }
  // Called with a rectangle dragged on the image (camera pixels, inclusive).
  std::function<void(int u0, int v0, int u1, int v1)> onRect;

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;

 private:
  QRectF target() const;
  QPointF toImage(QPointF widget) const;
  QImage image_;
  std::optional<QPointF> dragFrom_, dragTo_;
};

class FieldWidget : public QWidget {
 public:
  explicit FieldWidget(QWidget* parent = nullptr);
  void show(std::optional<FieldScene> scene);

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  std::optional<FieldScene> scene_;
};

class PlotWidget : public QWidget {
 public:
  explicit PlotWidget(QWidget* parent = nullptr);
  void show(const std::vector<PlotGroup>* groups);

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  const std::vector<PlotGroup>* groups_ = nullptr;
};

// The YUV point cloud (Figure 3.4); dragging turns it.
class CloudWidget : public QWidget {
 public:
  explicit CloudWidget(QWidget* parent = nullptr);
  void show(std::vector<CloudPoint> points);
  std::function<void(float dYaw, float dPitch)> onTurn;

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;

 private:
  std::vector<CloudPoint> points_;
  QPointF last_;
};

}  // namespace offnao::tool
