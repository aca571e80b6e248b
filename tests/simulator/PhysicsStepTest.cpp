// SimWorld's physics step (issue 15's match speed) skips work mj_step would do: the sensor stage
// of every step (a cycle's sensors come from its closing forward pass), and the position and
// velocity stages of a cycle's first step, reused from the previous cycle's closing forward pass.
// That must not change the physics: a copy of the same state stepped with plain mj_step (then
// mj_forward, as a cycle closes) stays with it through contacts coming and going (a robot falling
// limp, another standing, a ball rolling into it). Not bit for bit: MuJoCo's forward pass writes
// the renormalised free-joint quaternions back into qpos, so one forward pass more (mj_step's at
// a cycle's start) moves the last bits of the state; the bound is far below any physical effect.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "SimTestWorld.hpp"

namespace {

double maxDifference(const mjtNum* a, const mjtNum* b, int n) {
  double d = 0;
  for (int i = 0; i < n; ++i) d = std::max(d, std::fabs(a[i] - b[i]));
  return d;
}

}  // namespace

TEST(PhysicsStep, SameAsMjStep) {
  sim::SimWorld w(simtest::config(), {simtest::standingAt(0, 0, 0), simtest::standingAt(600, 0, 3.14)});
  // Reach the commanded poses first: from then on the controls stay what the reference copy
  // inherits (the servo targets have arrived, so nothing slews).
  for (int c = 0; c < 100; ++c) {
    w.command(0, sim::standPose(0.0f));  // limp: falls, its contacts change every cycle
    w.command(1, sim::standPose(1.0f));
    w.step10ms();
  }
  w.placeBall(300, 400, 0, -1500);  // rolls into robot 1's feet
  const mjModel* m = w.model();
  mjData* d = w.data();
  mjData* ref = mj_makeData(m);
  mj_copyData(ref, m, d);
  const int substeps = simtest::config().physics.substeps;
  double worstQpos = 0, worstQvel = 0, worstSensor = 0;
  for (int c = 0; c < 150; ++c) {
    // The reference first: the world changes the model's torque limits at a cycle's end (they
    // follow the motors' temperature), and the reference must step under the same ones.
    for (int k = 0; k < substeps; ++k) mj_step(m, ref);
    mj_forward(m, ref);
    w.command(0, sim::standPose(0.0f));
    w.command(1, sim::standPose(1.0f));
    w.step10ms();
    worstQpos = std::max(worstQpos, maxDifference(d->qpos, ref->qpos, m->nq));
    worstQvel = std::max(worstQvel, maxDifference(d->qvel, ref->qvel, m->nv));
    worstSensor = std::max(worstSensor, maxDifference(d->sensordata, ref->sensordata, m->nsensordata));
  }
  std::printf("largest differences from mj_step: qpos %.3g, qvel %.3g, sensors %.3g\n", worstQpos, worstQvel,
              worstSensor);
  EXPECT_LT(worstQpos, 1e-10);   // m or rad
  EXPECT_LT(worstQvel, 1e-8);    // m/s or rad/s
  EXPECT_LT(worstSensor, 1e-6);  // m/s^2 (the accelerometer through contact impacts), rad/s
  EXPECT_TRUE(w.fallen(0));      // the case the comparison was meant to cover did happen
  EXPECT_FALSE(w.fallen(1));
  mj_deleteData(ref);
}
