// §4.6 body exclusion: a crude box model of the parts of the Nao a camera can see (chest,
// shoulders, arms, thighs and knees, shins, feet), projected into the image to find, per image
// column, the row below which the pixels show the robot itself. The 2010 code modelled only the
// chest outline and noted the feet as future work; this model adds the limbs, each box moving
// with its link.
//
// The boxes enclose the V3 plastic shells with a few mm to spare; they are estimates from
// Aldebaran's published outline (573 mm tall, 273 mm across the shoulders, feet about 160 x 90
// mm), not URDF numbers (the URDF's collision shapes are 15 mm sticks).
#pragma once

#include <array>

#include "perception/kinematics/CameraGeometry.hpp"
#include "perception/kinematics/ForwardKinematics.hpp"

namespace kinematics {

struct BodyBox {
  const char* name;
  model::Link link;     // the frame the box moves with
  float min[3], max[3];  // mm, in that link's frame
};

inline constexpr std::array<BodyBox, 14> BODY_BOXES = {{
    // The chest's front face reaches up to the chest button's height and a little more
    // (the URDF puts the button at x 49.9, z 55.2); above it the shell slopes back to the neck.
    {"chest", model::Torso, {-55, -75, -40}, {57, 75, 90}},
    {"upper chest", model::Torso, {-55, -75, 90}, {25, 75, 115}},
    {"left shoulder", model::LShoulder, {-35, -20, -35}, {35, 40, 30}},
    {"right shoulder", model::RShoulder, {-35, -40, -35}, {35, 20, 30}},
    {"left upper arm", model::LBicep, {-10, -33, -33}, {105, 33, 33}},
    {"right upper arm", model::RBicep, {-10, -33, -33}, {105, 33, 33}},
    {"left forearm", model::LForeArm, {-10, -30, -30}, {120, 30, 30}},
    {"right forearm", model::RForeArm, {-10, -30, -30}, {120, 30, 30}},
    {"left thigh", model::LThigh, {-40, -45, -110}, {50, 45, 5}},
    {"right thigh", model::RThigh, {-40, -45, -110}, {50, 45, 5}},
    {"left shin", model::LTibia, {-35, -42, -100}, {50, 42, 10}},
    {"right shin", model::RTibia, {-35, -42, -100}, {50, 42, 10}},
    // Feet in the ankle frame: the sole is 45.11 mm below it.
    {"left foot", model::LAnkle, {-55, -45, -46}, {105, 45, -5}},
    {"right foot", model::RAnkle, {-55, -45, -46}, {105, 45, -5}},
}};

// Lowers g.bodyRow (it starts at the image height: no body) wherever a box covers a column.
// `cameraInTorso` is the camera's pose in the torso frame, `body` the link poses.
void projectBody(const BodyPose& body, const Eigen::Isometry3d& cameraInTorso, CameraGeometry& g);

}  // namespace kinematics
