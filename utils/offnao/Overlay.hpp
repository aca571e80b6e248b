// Image overlays (§3.2.2 Overview and Vision tabs, §4.7 kinematic calibration) as plain shapes
// in camera pixels, so the geometry is tested without Qt and the widgets only draw.
#pragma once

#include <cstdint>
#include <vector>

#include "perception/kinematics/CameraGeometry.hpp"
#include "perception/vision/VisionTypes.hpp"
#include "recording/RecordCodec.hpp"

namespace offnao::tool {

// Which overlays to draw (the Vision tab's check boxes).
enum Layer : std::uint32_t {
  kBall = 1u << 0,
  kPosts = 1u << 1,
  kRobots = 1u << 2,
  kFieldEdges = 1u << 3,
  kLinePoints = 1u << 4,
  kFieldLines = 1u << 5,  // the field's markings projected through the kinematic chain (§4.7)
  kHorizon = 1u << 6,
};
inline constexpr std::uint32_t kDetectionLayers = kBall | kPosts | kRobots | kFieldEdges | kLinePoints;

// Overlay colours (0xRRGGBB). The ball's is a colour no camera frame converts to (full red and
// blue without green: YUV422 of a field never gets there), so a screenshot test finds it.
inline constexpr std::uint32_t kBallRgb = 0xFF00FF;
inline constexpr std::uint32_t kEdgeRgb = 0x00FFFF;
inline constexpr std::uint32_t kLinePointRgb = 0x00FF00;
inline constexpr std::uint32_t kFieldLineRgb = 0xFF8000;
inline constexpr std::uint32_t kHorizonRgb = 0x8080FF;

struct Shape {
  enum Kind { Circle, Box, Line, Dot } kind = Line;
  float x1 = 0, y1 = 0, x2 = 0, y2 = 0;  // Circle: centre (x1, y1), radius x2; Box: corners
  std::uint32_t rgb = 0xFFFFFF;
  Layer layer = kBall;
};

// The detections of one frame as shapes (image of width x height camera pixels).
std::vector<Shape> detectionShapes(const vision::VisionFrame& v, std::uint32_t layers, int width, int height);

// The part of the line a u + b v + c = 0 inside [0, width) x [0, height); false if it misses.
bool clipLine(float a, float b, float c, int width, int height, Shape& out);

// §4.7: a camera's mount error as the calibration tab adjusts it (rad): turns about the
// camera's own axes, applied after the recorded pose (small angles: the same as the config's
// yaw/pitch offsets at the head, kinematics.cameraoffsetX/Y, to first order).
struct CameraOffsets {
  float yaw = 0;    // positive turns the camera left
  float pitch = 0;  // positive looks further down
  float roll = 0;   // positive turns the image clockwise
};

// The stream's "calibration" command's args for the change previewed over the robot's streamed
// camera poses (robot/transmitter/README.md): the yaw and pitch offsets of both cameras in
// degrees, relative (added to the robot's). Roll has no runswift option and is not sent.
nlohmann::json calibrationArgs(const std::array<CameraOffsets, 2>& change);

// The camera's geometry from a perception record's kinematics for an image of the frame's size.
kinematics::CameraGeometry geometryFor(const recording::KinematicsRecord& k, kinematics::Camera c, int width,
                                       int height, const CameraOffsets& offsets = {});

// The field's markings (FieldGeometry.hpp: lines, centre circle) seen by camera `g` of a robot at
// field pose `pose`, as line shapes (pieces of at most stepMm on the field, those with both ends
// in front of the camera and one in the image).
std::vector<Shape> fieldLineShapes(const kinematics::CameraGeometry& g, const AbsCoord& pose, float stepMm = 50);
// The horizon (§4.5) as a line shape, if it crosses the image.
std::vector<Shape> horizonShapes(const kinematics::CameraGeometry& g);

// YUYV to packed RGB888 (BT.601, as the robot's camera delivers), w * h * 3 bytes.
std::vector<std::uint8_t> yuyvToRgb(const std::vector<std::uint8_t>& yuyv, int width, int height);

}  // namespace offnao::tool
