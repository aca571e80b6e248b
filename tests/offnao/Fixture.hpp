// A small recording made with the recording library's writer (robot/recording), as the Off-Nao
// tests open it: one bottom-camera frame, the perception record of that frame (a ball detection,
// a pose with its covariance, a ball on the field, an obstacle) and some sensor frames.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "recording/RecordCodec.hpp"
#include "recording/RecordingFile.hpp"

namespace offnao::test {

// A camera pitched down by `pitch` (rad) at `heightMm`, looking along +x (CameraGeometry.hpp:
// R's columns are the camera's x (optical axis), y (left) and z (up) axes).
inline kinematics::RigidTransform cameraPose(float pitch, float heightMm) {
  kinematics::RigidTransform t;
  const float c = std::cos(pitch), s = std::sin(pitch);
  t.R = {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
  t.t = {50, 0, heightMm};
  return t;
}

// A uniform YUYV image.
inline std::vector<std::uint8_t> uniformFrame(int w, int h, std::uint8_t y, std::uint8_t u, std::uint8_t v) {
  std::vector<std::uint8_t> p(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 2);
  for (std::size_t i = 0; i + 3 < p.size(); i += 4) {
    p[i] = y;
    p[i + 1] = u;
    p[i + 2] = y;
    p[i + 3] = v;
  }
  return p;
}

struct Scene {
  int width = 640, height = 480;
  std::int64_t frameUs = 1'000'000;
  recording::PerceptionRecord perception;
  std::vector<std::uint8_t> pixels;

  Scene() {
    pixels = uniformFrame(width, height, 100, 128, 128);  // grey: nothing pure magenta or orange in it
    auto& p = perception;
    p.timestampUs = frameUs;
    p.cycle = 42;
    p.newFrame = true;
    p.frameUs = frameUs;
    p.kinematics.cameraToRobot[0] = cameraPose(0.0f, 500);
    p.kinematics.cameraToRobot[1] = cameraPose(0.69f, 460);
    p.detections.camera = kinematics::Camera::Bottom;
    p.detections.timestampUs = frameUs;
    p.detections.ballSeen = true;
    p.detections.ball.centreU = 412;
    p.detections.ball.centreV = 233;
    p.detections.ball.radiusPx = 25;
    auto& l = p.localisation;
    // Facing the right side line 750 mm away, which the bottom camera then sees (§4.7 overlay).
    l.pose.x = 1234;
    l.pose.y = -1300;
    l.pose.theta = -1.2f;
    l.pose.var = {250 * 250, 0, 0, 0, 120 * 120, 0, 0, 0, 0.01f};
    l.converged = true;
    l.mode = loc::Mode::Kalman;
    l.ballEgo.valid = true;
    l.ballEgo.x = 2000;
    l.ballEgo.y = 1000;
    l.numObstacles = 1;
    l.obstacles[0].x = 800;
    l.obstacles[0].y = 0;
    l.obstacles[0].var = 100 * 100;
    l.obstacles[0].type = loc::ObstacleType::Red;
  }
};

inline void writeRecording(const std::string& path, const Scene& s, int sensorFrames = 50) {
  recording::RecordingWriter w(path, 64u << 20, recording::header("fixture", "offnao test"));
  for (int i = 0; i < sensorFrames; ++i) {
    TouchFrame t;
    t.timestamp = s.frameUs - (sensorFrames - i) * 10'000;
    t.sequence = static_cast<std::uint64_t>(i);
    t.sensors.sensors[body::Sensors::InertialAccZ] = -9.81f + 0.1f * static_cast<float>(i % 5);
    t.sensors.sensors[body::Sensors::BatteryCharge] = 0.8f;
    t.sensors.sensors[body::Sensors::LFootFsrFrontLeft] = 0.5f;
    w.append(recording::encodeRecord(recording::encode(t)));
  }
  vision::CameraFrame f;
  f.yuyv = s.pixels.data();
  f.width = s.width;
  f.height = s.height;
  f.timestampUs = s.frameUs;
  f.which = kinematics::Camera::Bottom;
  w.append(recording::encodeRecord(recording::encode(f)));
  w.append(recording::encodeRecord(recording::encode(s.perception)));
}

}  // namespace offnao::test
