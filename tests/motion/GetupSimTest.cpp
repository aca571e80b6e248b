// Get-ups in the simulator (§6.11, §7.4): the fall guard's tree, a push at the chest, the .pos
// script of config/pos, the stand. GetupTrial is the trial of `motion_scenarios getup` (the
// figures over 20 tries are in utils/motion/README.md); here only what holds with margin:
// most of a few tries stand up and stay up.
#include <gtest/gtest.h>

#include "GetupTrial.hpp"
#include "SimRig.hpp"

using namespace motiontools;

namespace {

int stoodOf(bool front, int tries, int* landedRight, int* started) {
  const GetupScripts scripts = loadGetupScripts(defaultPosDir());
  int stood = 0;
  for (const TrialCondition& c : scenarioConditions(1, tries, front)) {
    TrialOptions o;
    o.timeout = 20;
    const TrialResult r = runGetupTrial(scripts, c, o);
    stood += r.stood;
    *landedRight += r.landed == (front ? 1 : -1);
    *started += r.getups > 0;
  }
  return stood;
}

}  // namespace

TEST(GetupSim, FromTheFrontMostTriesStandAndStayUp) {
  int landed = 0, started = 0;
  const int stood = stoodOf(true, 3, &landed, &started);
  EXPECT_EQ(landed, 3);   // a 3-5 N s push forwards lays it on its front
  EXPECT_EQ(started, 3);  // and the fall guard starts a get-up every time
  EXPECT_GE(stood, 2);    // 20/20 in motion_scenarios; 2 of 3 leaves a margin
}

// From the back (config/pos/getupBack.pos): the fall is seen, GETUP_BACK rolls the robot over
// its right side onto its face, and the front get-up, started by the guard, stands it up.
TEST(GetupSim, FromTheBackMostTriesStandAndStayUp) {
  int landed = 0, started = 0;
  const int stood = stoodOf(false, 3, &landed, &started);
  EXPECT_EQ(landed, 3);
  EXPECT_EQ(started, 3);
  EXPECT_GE(stood, 2);  // 20/20 in motion_scenarios (the roll, 25 Dec); 2 of 3 leaves a margin
}
