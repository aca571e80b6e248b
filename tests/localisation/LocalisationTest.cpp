// Chapter 5 on constructed observations: each update type brings a known pose back, outliers
// are refused, a kidnap hands over to the particle filter and back, bad input never corrupts
// the estimate, and the ball and obstacle filters track what they are shown.
#include <gtest/gtest.h>

#include <boost/program_options.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

#include "Synth.hpp"
#include "perception/localisation/Fixes.hpp"
#include "perception/localisation/Localiser.hpp"

using namespace loc;
using synth::Pose;

namespace {

constexpr float DEG = units::PI / 180;

LocalisationConfig config(bool full) {
  LocalisationConfig c;
  c.fullCovariance = full;
  return c;
}

PostObs post(const Pose& p, const field::Point& P, vision::Colour c, vision::PostSide s) {
  const RRCoord rr = synth::toRr(p, P.x, P.y);
  return {c, s, rr.distance, rr.heading, 100 * 100, 0.02f * 0.02f};
}

float headingError(float a, float b) { return std::abs(units::normaliseAngle(a - b)); }

// Feeds `frames` frames seen from `truth` (the robot standing still) into `l`.
// With `scan` the head sweeps +-60 degrees every 4 s, as the tour's head scans do.
void run(Localiser& l, synth::Scene& scene, const Pose& truth, synth::View v, int frames,
         LocalisationState& out, std::int64_t& t, bool scan = false) {
  for (int i = 0; i < frames; ++i) {
    t += 33333;
    if (scan) v.headYaw = 60 * DEG * std::sin(static_cast<float>(t) * 1e-6f * 2 * units::PI / 4);
    const vision::VisionFrame f = scene.frame(truth, v, t);
    LocalisationInput in;
    in.nowUs = t;
    in.frame = &f;
    in.footPressureKg = 4;
    l.tick(in, out);
  }
}

// `cycles` ticks of `in` without frames, 100 ms apart.
void tickFor(Localiser& l, LocalisationInput& in, LocalisationState& out, int cycles) {
  for (int i = 0; i < cycles; ++i) {
    in.nowUs += 100'000;
    l.tick(in, out);
  }
}

}  // namespace

TEST(FieldLineMap, SquaredDistanceToTheNearestLine) {
  const FieldLineMap m(3700, 2700, 500);
  EXPECT_NEAR(m.sqDistance(1000, field::SIDE_LINE_Y), 0, 60);           // on the side line (cell centre)
  EXPECT_NEAR(std::sqrt(m.sqDistance(1500, 1500)), 500, 10);            // 500 mm from the side line
  EXPECT_NEAR(std::sqrt(m.sqDistance(300, 0)), 300, 10);                // the halfway line and the circle
  EXPECT_EQ(m.sqDistance(5000, 0), m.clipSq());                         // off the map
  EXPECT_EQ(m.sqDistance(std::nanf(""), 0), m.clipSq());
}

TEST(Fixes, TwoPostsGiveThePoseAtCloseMidAndFarRange) {
  const LocalisationConfig cfg;
  const FieldModel field(cfg);
  for (const Pose& p : {Pose{2000, 300, 0.2f}, Pose{1200, -600, -0.3f}, Pose{-200, 400, 0.1f}, Pose{-1500, -200, 0.0f}}) {
    const PostObs L = post(p, field.post(vision::Yellow, vision::PostSide::Left), vision::Yellow, vision::PostSide::Left);
    const PostObs R = post(p, field.post(vision::Yellow, vision::PostSide::Right), vision::Yellow, vision::PostSide::Right);
    PoseFix f;
    ASSERT_TRUE(twoPostFix(cfg, field, L, R, f)) << p.x << "," << p.y;
    EXPECT_NEAR(f.pose[0], p.x, 5) << p.x << "," << p.y;
    if (f.axes & AX_Y) {
      EXPECT_NEAR(f.pose[1], p.y, 5) << p.x << "," << p.y;
    }
    EXPECT_LT(headingError(f.pose[2], p.theta), 0.2f * DEG);
    // Far range (4 m and more): the width-wise position is not used (§5.3.2.1).
    const float meanD = 0.5f * (L.d + R.d);
    EXPECT_EQ((f.axes & AX_Y) != 0, meanD < cfg.farRangeMm);
  }
  // Sides unknown (Either): the one further left is the left post.
  const Pose p{1000, 200, 0.1f};
  PostObs a = post(p, field.post(vision::Yellow, vision::PostSide::Right), vision::Yellow, vision::PostSide::Either);
  PostObs b = post(p, field.post(vision::Yellow, vision::PostSide::Left), vision::Yellow, vision::PostSide::Either);
  PoseFix f;
  ASSERT_TRUE(twoPostFix(cfg, field, a, b, f));
  EXPECT_NEAR(f.pose[0], p.x, 5);
  EXPECT_NEAR(f.pose[1], p.y, 5);
  // Own goal (blue) from the other half.
  const Pose q{-1800, 500, 3.0f};
  a = post(q, field.post(vision::Blue, vision::PostSide::Left), vision::Blue, vision::PostSide::Left);
  b = post(q, field.post(vision::Blue, vision::PostSide::Right), vision::Blue, vision::PostSide::Right);
  ASSERT_TRUE(twoPostFix(cfg, field, a, b, f));
  EXPECT_NEAR(f.pose[0], q.x, 5);
  EXPECT_NEAR(f.pose[1], q.y, 5);
  EXPECT_LT(headingError(f.pose[2], q.theta), 0.2f * DEG);
}

// A post whose base is hidden (a robot in front of it) has its distance from its width: a pixel
// either way moves it by 6 % at 4 m, and the difference of the two distances no longer places
// the robot along the goal. The fix then keeps only the depth, which stays right.
TEST(Fixes, ADistanceFromAPostsWidthFixesOnlyTheDepth) {
  const LocalisationConfig cfg;
  const FieldModel field(cfg);
  const Pose p{-1000, -200, 0.0f};  // loc_two.scn's red robot, 4 m from the yellow goal
  PostObs L = post(p, field.post(vision::Yellow, vision::PostSide::Left), vision::Yellow, vision::PostSide::Left);
  const PostObs R = post(p, field.post(vision::Yellow, vision::PostSide::Right), vision::Yellow, vision::PostSide::Right);
  L.d *= 1.07f;  // the width's error
  PoseFix f;
  ASSERT_TRUE(twoPostFix(cfg, field, L, R, f));
  EXPECT_GT(std::abs(f.pose[1] - p.y), 500) << "the distances' difference misplaces it sideways";
  L.dFromWidth = true;
  ASSERT_TRUE(twoPostFix(cfg, field, L, R, f));
  EXPECT_EQ(f.axes, AX_X);
  EXPECT_NEAR(f.pose[0], p.x, 150);
}

TEST(Fixes, PostAndEdgeHypothesesContainTheTruth) {
  const LocalisationConfig cfg;
  const FieldModel field(cfg);
  const Pose p{2000, 900, 0.0f};
  const PostObs po = post(p, field.post(vision::Yellow, vision::PostSide::Left), vision::Yellow, vision::PostSide::Either);
  const EdgeLine& goalEdge = field.edges()[0];
  const EdgeObs e{goalEdge.distance(p.x, p.y), units::normaliseAngle(goalEdge.normal - p.theta), 100 * 100, 0.03f * 0.03f};
  std::array<PoseFix, 8> h;
  const int n = postEdgeHypotheses(cfg, field, po, e, nullptr, h);
  ASSERT_GE(n, 1);
  bool found = false;
  for (int i = 0; i < n; ++i)
    found |= std::hypot(h[static_cast<std::size_t>(i)].pose[0] - p.x, h[static_cast<std::size_t>(i)].pose[1] - p.y) < 5;
  EXPECT_TRUE(found);
  EXPECT_LE(n, 8);
}

TEST(Fixes, FieldEdgeFixesHeadingAndOneCoordinate) {
  const LocalisationConfig cfg;
  const FieldModel field(cfg);
  const Pose p{1500, -700, 0.6f};
  const EdgeLine& side = field.edges()[2];  // +y
  const EdgeObs e{side.distance(p.x, p.y), units::normaliseAngle(side.normal - p.theta), 100, 0.001f};
  // From an estimate 30 degrees off the edge is still matched (within 45, §5.3.1.1).
  const int k = matchEdge(field, p.theta + 30 * DEG, e);
  ASSERT_EQ(k, 2);
  const PoseFix f = edgeFix(field.edges()[2], e, {0, 0, 0});
  EXPECT_EQ(f.axes, AX_Y | AX_T);
  EXPECT_NEAR(f.pose[1], p.y, 0.5f);
  EXPECT_NEAR(f.pose[2], p.theta, 1e-4f);
  EXPECT_NE(matchEdge(field, p.theta + 60 * DEG, e), 2);  // 60 degrees off: not this edge
}

TEST(Fixes, SinglePostGivesThePointOnItsCircleNearestTheEstimate) {
  const LocalisationConfig cfg;
  const FieldModel field(cfg);
  const Pose p{1000, 0, 0};
  const field::Point P = field.post(vision::Yellow, vision::PostSide::Left);
  const PostObs o = post(p, P, vision::Yellow, vision::PostSide::Left);
  PoseFix f;
  ASSERT_TRUE(singlePostFix(cfg, field, o, {1100, 50, 0.05f}, f));
  EXPECT_NEAR(std::hypot(f.pose[0] - P.x, f.pose[1] - P.y), o.d, 1);
  EXPECT_LT(std::hypot(f.pose[0] - p.x, f.pose[1] - p.y), 150);
}

TEST(Fixes, FieldLinesPullAnOffsetEstimateBack) {
  const LocalisationConfig cfg;
  const FieldModel field(cfg);
  const FieldLineMap map(field.halfCarpetX(), field.halfCarpetY(), cfg.lineClipMm);
  synth::Scene scene(field);
  synth::View v;
  v.posts = v.edges = false;
  v.halfFovRad = 60 * DEG;
  const Pose p{-900, 800, 2.5f};  // facing the own goal box corner and the side line
  const vision::VisionFrame vf = scene.frame(p, v);
  FrameObs obs;
  sanitise(vf, cfg, obs);
  ASSERT_GE(obs.numLinePoints, cfg.lineMinPoints);
  EXPECT_LT(lineCost(map, obs, p.x, p.y, p.theta), 50);
  PoseFix f;
  ASSERT_TRUE(fieldLineFix(cfg, map, obs, {p.x + 120, p.y - 90, p.theta + 3 * DEG}, f));
  EXPECT_LT(std::hypot(f.pose[0] - p.x, f.pose[1] - p.y), 60);
  EXPECT_LT(headingError(f.pose[2], p.theta), 1.5f * DEG);
  EXPECT_LT(lineCost(map, obs, f.pose[0], f.pose[1], f.pose[2]), lineCost(map, obs, p.x + 120, p.y - 90, p.theta + 3 * DEG));
}

class BothFilters : public ::testing::TestWithParam<bool> {};
INSTANTIATE_TEST_SUITE_P(Localisation, BothFilters, ::testing::Values(false, true),
                         [](const auto& param) { return param.param ? "Full" : "Diagonal"; });

TEST_P(BothFilters, EachUpdateTypeBringsAKnownPoseBack) {
  const LocalisationConfig cfg = config(GetParam());
  const FieldModel field(cfg);
  synth::Scene scene(field);
  struct Case {
    const char* name;
    Pose truth;
    synth::View view;
  };
  // What each view sees from its pose: "two posts" both yellow posts (2.5 m), "one post" the
  // yellow left one alone (its side unknown), "edges" the left side edge alone, "lines" the own
  // half's lines, "all" everything within 30 degrees.
  synth::View postsOnly, edgesOnly, linesOnly, all;
  postsOnly.edges = postsOnly.lines = false;
  edgesOnly.posts = edgesOnly.lines = false;
  linesOnly.posts = linesOnly.edges = false;
  linesOnly.halfFovRad = 60 * DEG;
  const Case cases[] = {
      {"two posts", {500, 200, 0.0f}, postsOnly},
      {"one post", {2000, 1600, -0.6f}, postsOnly},
      {"edges", {2400, 1200, 0.9f}, edgesOnly},
      {"lines", {-900, 800, 2.5f}, linesOnly},
      {"all", {500, -900, 0.4f}, all},
  };
  for (const Case& c : cases) {
    Localiser l(cfg);
    // Start near the truth (tracking): 200 mm and 8 degrees off.
    // (Within 2 sd of the observations' heading noise: the report's outlier test compares with
    // the observation's variance alone, §5.4, so a start further off is refused as an outlier.)
    l.setPose(c.truth.x + 150, c.truth.y - 130, c.truth.theta + 4 * DEG, 300, 15 * DEG);
    LocalisationState out;
    std::int64_t t = 0;
    const float e0 = std::hypot(150.0f, 130.0f);
    run(l, scene, c.truth, c.view, 60, out, t);
    const float e = std::hypot(out.pose.x - c.truth.x, out.pose.y - c.truth.y);
    if (std::string(c.name) == "one post") {
      // One post fixes the distance to it only (the position along its circle stays).
      const field::Point P = field.post(vision::Yellow, vision::PostSide::Left);
      EXPECT_NEAR(std::hypot(out.pose.x - P.x, out.pose.y - P.y), std::hypot(c.truth.x - P.x, c.truth.y - P.y), 40)
          << c.name;
      EXPECT_EQ(out.mode, Mode::Kalman) << c.name;
      continue;
    }
    EXPECT_LT(e, c.view.edges && !c.view.posts ? e0 : 60) << c.name;  // an edge alone fixes one axis
    EXPECT_LT(headingError(out.pose.theta, c.truth.theta), 2 * DEG) << c.name;
    EXPECT_EQ(out.mode, Mode::Kalman) << c.name;
    EXPECT_GT(out.updates, 0u) << c.name;
  }
}

// Half time: the teams change ends, and the GameController gives us the other goal colour. The
// robot has not moved, but in our field frame (own goal at -x) it now stands at the mirrored
// spot; the localiser turns its estimate over at once instead of taking the change for a kidnap.
TEST_P(BothFilters, TheGameControllersGoalColourChangesTheEnds) {
  LocalisationConfig cfg = config(GetParam());
  cfg.opponentGoal = vision::Yellow;
  const FieldModel before(cfg);
  LocalisationConfig swapped = cfg;
  swapped.opponentGoal = vision::Blue;
  const FieldModel after(swapped);
  synth::Scene sceneBefore(before), sceneAfter(after);
  const Pose truth{1500, 600, 0.3f};
  const Pose mirrored{-1500, -600, units::normaliseAngle(0.3f + units::PI)};
  Localiser l(cfg);
  l.setPose(truth.x + 100, truth.y - 80, truth.theta + 2 * DEG, 300, 10 * DEG);
  LocalisationState out;
  std::int64_t t = 0;
  run(l, sceneBefore, truth, synth::View{}, 60, out, t);
  ASSERT_LT(std::hypot(out.pose.x - truth.x, out.pose.y - truth.y), 60);
  for (int i = 0; i < 30; ++i) {
    t += 33333;
    const vision::VisionFrame f = sceneAfter.frame(mirrored, synth::View{}, t);
    LocalisationInput in;
    in.nowUs = t;
    in.frame = &f;
    in.footPressureKg = 4;
    in.opponentGoal = vision::Blue;   // we now attack the blue goal
    l.tick(in, out);
    EXPECT_LT(std::hypot(out.pose.x - mirrored.x, out.pose.y - mirrored.y), 80) << "frame " << i;
    EXPECT_LT(headingError(out.pose.theta, mirrored.theta), 4 * DEG) << "frame " << i;
    EXPECT_EQ(out.mode, Mode::Kalman) << "frame " << i << ": taken for a kidnap";
  }
  EXPECT_EQ(out.endChanges, 1u);
  // No colour (no GameController, or both goals alike): the ends stay as they are.
  LocalisationInput none;
  none.nowUs = t + 33333;
  none.footPressureKg = 4;
  l.tick(none, out);
  EXPECT_EQ(out.endChanges, 1u);
}

TEST_P(BothFilters, AnOutlierIsRejectedAndLeavesTheEstimate) {
  const LocalisationConfig cfg = config(GetParam());
  PoseFilter kf(cfg);
  kf.reset(1000, 500, 0.2f, 50, 2 * DEG);
  const FieldModel field(cfg);
  const Pose truth{1000, 500, 0.2f};
  const field::Point P = field.post(vision::Yellow, vision::PostSide::Left);
  PostObs o = post(truth, P, vision::Yellow, vision::PostSide::Left);
  // One post, as each filter takes it (§5.3.1.2): the full one directly, the report's as a fix.
  auto update = [&]() {
    if (cfg.fullCovariance) return kf.updatePost(P, o.d, o.h, o.varD, o.varH);
    PoseFix f;
    EXPECT_TRUE(singlePostFix(cfg, field, o, kf.mean(), f));
    return kf.updatePose(f.pose, f.var, f.axes, false);
  };
  o.d += 2500;  // a post 2.5 m further than it is
  UpdateResult r = update();
  EXPECT_TRUE(r.outlier);
  EXPECT_FALSE(r.applied);
  EXPECT_GT(r.error, cfg.outlierGate);
  EXPECT_FLOAT_EQ(kf.mean()[0], 1000);
  EXPECT_FLOAT_EQ(kf.mean()[1], 500);
  // A true observation passes.
  o.d -= 2500;
  EXPECT_TRUE(update().applied);
}

TEST_P(BothFilters, AKidnapSwitchesToTheParticleFilterAndCollapsesBack) {
  const LocalisationConfig cfg = config(GetParam());
  const FieldModel field(cfg);
  synth::Scene scene(field, 7);
  synth::View v;
  v.noiseMm = 30, v.noiseRad = 1 * DEG;
  Localiser l(cfg);
  const Pose a{1000, -500, 0.2f};
  l.setPose(a.x, a.y, a.theta, 100, 5 * DEG);
  LocalisationState out;
  std::int64_t t = 0;
  run(l, scene, a, v, 30, out, t);
  ASSERT_EQ(out.mode, Mode::Kalman);
  // Carried 2 m and turned, without any odometry: the observations no longer fit.
  const Pose b{-900, 300, 2.0f};  // 2.07 m away, turned 1.8 rad
  bool sawParticle = false;
  int frames = 0;
  for (; frames < 300; ++frames) {
    run(l, scene, b, v, 1, out, t, true);
    sawParticle |= out.mode == Mode::Particle;
    if (sawParticle && out.mode == Mode::Kalman && std::hypot(out.pose.x - b.x, out.pose.y - b.y) < 300) break;
  }
  EXPECT_TRUE(sawParticle);
  EXPECT_LT(frames, 300);
  run(l, scene, b, v, 60, out, t, true);
  EXPECT_EQ(out.mode, Mode::Kalman);
  EXPECT_LT(std::hypot(out.pose.x - b.x, out.pose.y - b.y), 150);
  EXPECT_LT(headingError(out.pose.theta, b.theta), 5 * DEG);
}

// A wrong estimate that the outlier test protects: every two-post fix (needing no prior) is
// refused. With the kidnap factor out of the way (threshold above its clip), the refusals alone
// start the particle filter, which finds the robot; with that switched off it stays lost.
TEST_P(BothFilters, RefusedTwoPostFixesStartTheParticleFilter) {
  for (const bool lockoutOn : {true, false}) {
    LocalisationConfig cfg = config(GetParam());
    cfg.kidnapThreshold = 20;  // above kidnapClip: never
    if (!lockoutOn) cfg.globalRejectLost = 1.01f;
    const FieldModel field(cfg);
    synth::Scene scene(field, 3);
    synth::View v;
    v.lines = v.edges = false;  // only the posts: nothing else can bring it back
    v.noiseMm = 30, v.noiseRad = 1 * DEG;
    Localiser l(cfg);
    const Pose truth{-500, 300, 0.05f};  // both yellow posts in view, 3.5 m away
    l.setPose(truth.x - 900, truth.y - 1200, truth.theta + 0.4f, 100, 5 * DEG);
    LocalisationState out;
    std::int64_t t = 0;
    run(l, scene, truth, v, 150, out, t);
    const float err = std::hypot(out.pose.x - truth.x, out.pose.y - truth.y);
    if (lockoutOn) {
      EXPECT_EQ(out.lockouts, 1u);
      EXPECT_EQ(out.mode, Mode::Kalman);
      EXPECT_LT(err, 200);
    } else {
      EXPECT_EQ(out.lockouts, 0u);
      EXPECT_GT(err, 1000) << "without the lockout test the estimate was expected to stay lost";
    }
  }
}

// A run of bad observations (here field lines seen as from 1.5 m away: they give no
// particles, and neither do the right ones after them) raises the kidnap factor and starts the particle filter although the robot was
// not moved; once the frames agree with the Kalman filter again the factor falls and the
// particle filter is called off, the pose where it was (it collapsed onto a wrong hypothesis
// 3.5 m away in the simulator instead).
TEST_P(BothFilters, BadObservationsThatPassAreNoKidnap) {
  if (!GetParam()) GTEST_SKIP() << "the Diagonal filter (the report's) does not outlier-test line fixes";
  const LocalisationConfig cfg = config(GetParam());
  const FieldModel field(cfg);
  synth::Scene scene(field, 5);
  synth::View v;
  Localiser l(cfg);
  const Pose a{-800, 400, 0.3f};
  l.setPose(a.x, a.y, a.theta, 100, 5 * DEG);
  LocalisationState out;
  std::int64_t t = 0;
  run(l, scene, a, v, 30, out, t);
  ASSERT_EQ(out.mode, Mode::Kalman);
  synth::View linesOnly = v;
  linesOnly.posts = linesOnly.edges = false;
  const Pose wrong{700, -300, 1.2f};
  int frames = 0;
  for (; frames < 200 && out.mode == Mode::Kalman; ++frames) run(l, scene, wrong, linesOnly, 1, out, t);
  ASSERT_EQ(out.mode, Mode::Particle) << "the factor never passed the threshold";
  // Right again, still only lines: nothing the particle filter could be made from, so only
  // calling it off brings the (right) Kalman estimate back.
  run(l, scene, a, linesOnly, 90, out, t, true);
  EXPECT_EQ(out.mode, Mode::Kalman);
  EXPECT_TRUE(out.converged);
  EXPECT_LT(std::hypot(out.pose.x - a.x, out.pose.y - a.y), 150);
  EXPECT_LT(headingError(out.pose.theta, a.theta), 5 * DEG);
}

TEST_P(BothFilters, APickupStartsTheParticleFilterWhichFindsTheRobot) {
  const LocalisationConfig cfg = config(GetParam());
  const FieldModel field(cfg);
  synth::Scene scene(field, 3);
  synth::View v;
  Localiser l(cfg);
  l.setPose(0, 0, 0, 100, 5 * DEG);
  LocalisationState out;
  LocalisationInput in;
  in.nowUs = 1'000'000;
  in.action = ActionCommand::Body::REF_PICKUP;
  l.tick(in, out);
  EXPECT_EQ(out.mode, Mode::Particle);
  EXPECT_GT(out.kidnapFactor, cfg.kidnapThreshold);
  EXPECT_GT(out.pose.var[0], 1e6f);
  std::int64_t t = in.nowUs;
  const Pose p{-1400, 900, -2.4f};  // put down facing the own goal
  run(l, scene, p, v, 240, out, t, true);
  EXPECT_EQ(out.mode, Mode::Kalman);
  EXPECT_LT(std::hypot(out.pose.x - p.x, out.pose.y - p.y), 150);
  EXPECT_LT(headingError(out.pose.theta, p.theta), 5 * DEG);
}

TEST_P(BothFilters, FeetOffTheGroundArePickedUp) {
  const LocalisationConfig cfg = config(GetParam());
  Localiser l(cfg);
  l.setPose(0, 0, 0, 100, 0.1f);
  LocalisationState out;
  LocalisationInput in;
  in.footPressureKg = 0.05f;
  tickFor(l, in, out, 5);
  EXPECT_TRUE(l.pickedUp());
  EXPECT_EQ(out.mode, Mode::Particle);
}

// Lying after a fall and getting up the feet carry nothing either: that is not a pick-up (which
// throws the pose away), and when the get-up ends the pose is kept but less certain, since the
// fall turned the robot by what no odometry reported.
TEST_P(BothFilters, AFallIsNotAPickUpButLeavesThePoseLessCertain) {
  using Body = ActionCommand::Body;
  const LocalisationConfig cfg = config(GetParam());
  Localiser l(cfg);
  l.setPose(500, 300, 0.4f, 100, 0.05f);
  LocalisationState out;
  LocalisationInput in;
  in.footPressureKg = 4;
  tickFor(l, in, out, 1);
  const float varBefore = out.pose.var[8];
  in.footPressureKg = 0.05f;
  for (const Body::ActionType a : {Body::DEAD, Body::GETUP_FRONT}) {
    in.action = a;
    tickFor(l, in, out, 20);  // 2 s each, far past the pick-up's 0.3 s
    EXPECT_FALSE(l.pickedUp());
  }
  EXPECT_EQ(out.mode, Mode::Kalman);
  in.action = Body::WALK;
  in.footPressureKg = 4;
  tickFor(l, in, out, 1);
  EXPECT_NEAR(out.pose.x, 500, 1);
  EXPECT_NEAR(out.pose.theta, 0.4f, 1e-3f);
  EXPECT_GT(out.pose.var[8], varBefore + 0.9f * units::deg2rad(cfg.fallSdDeg) * units::deg2rad(cfg.fallSdDeg));
  // Standing on the feet the whole time, nothing changes.
  Localiser still(cfg);
  still.setPose(500, 300, 0.4f, 100, 0.05f);
  LocalisationInput s;
  s.footPressureKg = 4;
  tickFor(still, s, out, 2);
  EXPECT_LT(out.pose.var[8], 0.01f);
}

TEST_P(BothFilters, BadInputNeverCorruptsTheEstimate) {
  const LocalisationConfig cfg = config(GetParam());
  const FieldModel field(cfg);
  synth::Scene scene(field);
  Localiser l(cfg);
  const Pose p{800, 400, 0.3f};
  l.setPose(p.x, p.y, p.theta, 100, 5 * DEG);
  LocalisationState out;
  std::int64_t t = 0;
  const float nan = std::nanf("");
  for (int i = 0; i < 50; ++i) {
    vision::VisionFrame f = scene.frame(p, synth::View{}, t += 33333);
    // Every kind of garbage: NaN and infinite distances and headings, a post 100 km away, a
    // negative variance, an unknown post colour, absurd counts, NaN odometry every other cycle.
    f.numPosts = 2;
    f.posts[0].rr.distance = i % 2 ? nan : 1e8f;
    f.posts[1].rr.heading = std::numeric_limits<float>::infinity();
    f.posts[1].colour = vision::Orange;
    f.numEdges = 1;
    f.edges[0].groundValid = true;
    f.edges[0].rr.distance = 2000;
    f.edges[0].rr.var[0] = -5;
    f.numLinePoints = 1000;
    for (auto& lp : f.linePoints) lp.rr.distance = i % 3 ? nan : 5e7f;
    f.ballSeen = true;
    f.ball.rrValid = true;
    f.ball.rr.distance = nan;
    f.numRobots = -3;
    LocalisationInput in;
    in.nowUs = t;
    in.frame = &f;
    in.odometry = i % 2 ? Odometry{nan, 0, 0} : Odometry{0, 0, 0};
    in.footPressureKg = nan;
    in.sonarMm = {nan, -1};
    l.tick(in, out);
  }
  EXPECT_TRUE(std::isfinite(out.pose.x) && std::isfinite(out.pose.y) && std::isfinite(out.pose.theta));
  for (float v : out.pose.var) EXPECT_TRUE(std::isfinite(v));
  EXPECT_NEAR(out.pose.x, p.x, 30);
  EXPECT_NEAR(out.pose.y, p.y, 30);
  EXPECT_LT(headingError(out.pose.theta, p.theta), 1 * DEG);
  EXPECT_GT(out.rejectedInput, 50u);
  EXPECT_FALSE(out.ballEgo.valid);
  // A NaN handed straight to the filter is ignored.
  PoseFilter kf(cfg);
  kf.reset(1, 2, 0.5f, 10, 0.1f);
  EXPECT_FALSE(kf.updatePose({nan, 0, 0}, {1, 1, 1}, AX_ALL, true).applied);
  EXPECT_FALSE(kf.updatePost({0, 0}, nan, 0, 1, 1).applied);
  kf.predict({nan, 1, 1}, 1);
  EXPECT_FLOAT_EQ(kf.mean()[0], 1);
}

TEST(ParticleFilter, GenerationFollowsTheReportsPriorities) {
  const LocalisationConfig cfg;
  const FieldModel field(cfg);
  ParticleFilter pf(cfg, field);
  Eigen::Vector3f out;
  FrameObs obs;
  // One edge: particles every 200 mm along each edge, at most about 110 on the 2010 carpet.
  obs.numEdges = 1;
  obs.edges[0] = {1000, 0.3f, 100 * 100, 0.05f * 0.05f};
  pf.start();
  EXPECT_FALSE(pf.update(obs, out));
  const float perimeter = 4 * (field.halfCarpetX() + field.halfCarpetY());
  EXPECT_LE(pf.particles().size(), static_cast<std::size_t>(perimeter / cfg.lineStepMm) + 4);
  EXPECT_GT(pf.particles().size(), 30u);
  // Two edges: one particle per corner.
  obs.numEdges = 2;
  obs.edges[1] = {800, 0.3f + units::PI / 2, 100 * 100, 0.05f * 0.05f};
  pf.start();
  pf.update(obs, out);
  EXPECT_EQ(pf.particles().size(), 4u);
  // One post of unknown side: two circles of at most 36.
  obs.numEdges = 0;
  obs.numPosts = 1;
  obs.posts[0] = {vision::Yellow, vision::PostSide::Either, 1500, 0.1f, 150 * 150, 0.03f * 0.03f};
  pf.start();
  pf.update(obs, out);
  EXPECT_LE(pf.particles().size(), 72u);
  EXPECT_GT(pf.particles().size(), 18u);  // both circles, clipped to where a robot can be
  for (const auto& q : pf.particles()) {   // the field and localisation.playmargin beyond it
    EXPECT_LE(std::abs(q.x), field::LENGTH / 2 + cfg.playMarginMm);
    EXPECT_LE(std::abs(q.y), field::WIDTH / 2 + cfg.playMarginMm);
  }
  // Two posts: one particle, collapsed at once.
  const Pose p{1500, 300, 0.1f};
  obs.numPosts = 2;
  obs.posts[0] = post(p, field.post(vision::Yellow, vision::PostSide::Left), vision::Yellow, vision::PostSide::Left);
  obs.posts[1] = post(p, field.post(vision::Yellow, vision::PostSide::Right), vision::Yellow, vision::PostSide::Right);
  pf.start();
  ASSERT_TRUE(pf.update(obs, out));
  EXPECT_NEAR(out[0], p.x, 5);
  EXPECT_NEAR(out[1], p.y, 5);
  EXPECT_FALSE(pf.active());
}

// A particle filter started on a suspicion (the kidnap factor, no pick-up) keeps the pose
// believed so far among its particles: where the generation's particles only come near the
// truth (one post: a circle 10 degrees a particle, 220 mm apart at 2.5 m), the collapse lands on
// the believed pose when it is right, not on the nearest circle particle; the odometry moves it
// until a frame generates. Without it the same frames collapse 200 mm off.
TEST(ParticleFilter, TheBelievedPoseIsOneMoreHypothesis) {
  const LocalisationConfig cfg;
  const FieldModel field(cfg);
  const field::Point L = field.post(vision::Yellow, vision::PostSide::Left);
  // Half-way between two of the circle's particles (every 10 degrees round the left post).
  const float a = 185 * DEG, d = 2500;
  const float x = L.x + d * std::cos(a), y = L.y + d * std::sin(a);
  const Pose truth{x, y, std::atan2(L.y - y, L.x - x) - 0.2f};
  FrameObs one, two;
  one.numPosts = 1;
  one.posts[0] = post(truth, L, vision::Yellow, vision::PostSide::Left);
  two.numPosts = 2;
  two.posts[0] = one.posts[0];
  two.posts[1] = post(truth, field.post(vision::Yellow, vision::PostSide::Right), vision::Yellow, vision::PostSide::Right);
  const auto collapse = [&](ParticleFilter& pf, std::size_t* made) {
    Eigen::Vector3f out;
    if (pf.update(one, out)) return out;
    if (made) *made = pf.particles().size();
    for (int i = 0; i < 60; ++i)
      if (pf.update(two, out)) return out;
    ADD_FAILURE() << "no collapse in 60 frames";
    return out;
  };
  ParticleFilter with(cfg, field), without(cfg, field);
  // Believed 300 mm behind, and walked 300 mm forward before the first frame.
  with.start(Eigen::Vector3f(truth.x - 300 * std::cos(truth.theta), truth.y - 300 * std::sin(truth.theta), truth.theta));
  with.predict({300, 0, 0});
  without.start();
  std::size_t madeWith = 0, madeWithout = 0;
  const Eigen::Vector3f w = collapse(with, &madeWith), wo = collapse(without, &madeWithout);
  EXPECT_EQ(madeWith, madeWithout + 1);
  EXPECT_LT(std::hypot(w[0] - truth.x, w[1] - truth.y), 20);
  EXPECT_LT(headingError(w[2], truth.theta), 1 * DEG);
  EXPECT_GT(std::hypot(wo[0] - truth.x, wo[1] - truth.y), 150) << "the circle was expected to miss the truth";
}

// Two posts without a width-wise fix: particles along the circle of the subtended angle, each
// seeing the posts at their observed bearings, the truth among them; no collapse on one frame.
TEST(ParticleFilter, TwoPostsWithoutAWidthwiseFixMakeTheCircle) {
  const LocalisationConfig cfg;
  const FieldModel field(cfg);
  ParticleFilter pf(cfg, field);
  const Pose p{-1000, -200, 0.0f};
  FrameObs obs;
  obs.numPosts = 2;
  obs.posts[0] = post(p, field.post(vision::Yellow, vision::PostSide::Left), vision::Yellow, vision::PostSide::Left);
  obs.posts[1] = post(p, field.post(vision::Yellow, vision::PostSide::Right), vision::Yellow, vision::PostSide::Right);
  obs.posts[0].d *= 1.07f;
  obs.posts[0].dFromWidth = true;
  pf.start();
  Eigen::Vector3f out;
  EXPECT_FALSE(pf.update(obs, out));
  ASSERT_GT(pf.particles().size(), 20u);
  float nearest = 1e9f;
  for (const auto& q : pf.particles()) {
    for (int i = 0; i < 2; ++i) {
      const PostObs& o = obs.posts[static_cast<std::size_t>(i)];
      const field::Point P = field.post(vision::Yellow, o.side);
      EXPECT_LT(headingError(std::atan2(P.y - q.y, P.x - q.x) - q.theta, o.h), 0.5f * DEG);
    }
    nearest = std::min(nearest, std::hypot(q.x - p.x, q.y - p.y));
  }
  EXPECT_LT(nearest, 100);
}

TEST(BallFilter, AStillBallAndARollingBall) {
  const LocalisationConfig cfg;
  const FieldModel field(cfg);
  synth::Scene scene(field, 11);
  Localiser l(cfg);
  const Pose p{-500, 0, 0};
  l.setPose(p.x, p.y, p.theta, 30, 1 * DEG);
  LocalisationState out;
  std::int64_t t = 0;
  for (int i = 0; i < 60; ++i) {
    vision::VisionFrame f = scene.frame(p, synth::View{}, t += 33333);
    scene.addBall(p, 500, 300, f, 20);
    LocalisationInput in;
    in.nowUs = t;
    in.frame = &f;
    l.tick(in, out);
  }
  ASSERT_TRUE(out.ballEgo.valid);
  EXPECT_NEAR(out.ballEgo.x, 500, 40);
  EXPECT_NEAR(out.ballEgo.y, 300, 40);
  EXPECT_LT(std::hypot(out.ballEgo.vx, out.ballEgo.vy), 100);
  EXPECT_NEAR(out.ballRr.x, 1000, 50);
  EXPECT_EQ(out.ballRr.framesSinceSeen, 0);
  // Rolling at 600 mm/s along -y (friction off for an exact check).
  LocalisationConfig c2 = cfg;
  c2.ballFriction = 0;
  Localiser l2(c2);
  l2.setPose(p.x, p.y, p.theta, 30, 1 * DEG);
  t = 0;
  for (int i = 0; i < 60; ++i) {
    t += 33333;
    const float by = 1000 - 600 * static_cast<float>(t) * 1e-6f;
    vision::VisionFrame f = scene.frame(p, synth::View{}, t);
    scene.addBall(p, 800, by, f, 10);
    LocalisationInput in;
    in.nowUs = t;
    in.frame = &f;
    l2.tick(in, out);
  }
  EXPECT_NEAR(out.ballEgo.vy, -600, 90);
  EXPECT_NEAR(out.ballEgo.vx, 0, 90);
}

TEST(BallFilter, TheTeamBallHelpsARobotThatCannotSeeIt) {
  const LocalisationConfig cfg;
  Localiser l(cfg);
  l.setPose(0, 0, 0, 100, 0.1f);
  LocalisationState out;
  TeamBall mate{1200, -400, {200 * 200, 0, 0, 200 * 200}, 900'000};
  LocalisationInput in;
  in.nowUs = 1'000'000;
  in.teamBalls = std::span<const TeamBall>(&mate, 1);
  l.tick(in, out);
  EXPECT_FALSE(out.ballEgo.valid);
  ASSERT_TRUE(out.ballTeam.valid);
  EXPECT_FLOAT_EQ(out.ballTeam.x, 1200);
  EXPECT_FLOAT_EQ(out.ballTeam.y, -400);
  // A stale one does not count.
  mate.seenUs = -10'000'000;
  l.tick(in, out);
  EXPECT_FALSE(out.ballTeam.valid);
}

TEST(ObstacleFilter, TracksARobotByOdometryAndForgetsIt) {
  LocalisationConfig cfg;
  cfg.obstacleMaxLost = 20;
  ObstacleFilter f(cfg);
  ASSERT_TRUE(f.observe(1000, 0.1f, 100 * 100, ObstacleType::Red, false));
  ASSERT_TRUE(f.observe(1030, 0.12f, 100 * 100, ObstacleType::Red, false));  // the same one
  EXPECT_EQ(f.size(), 1);
  ASSERT_TRUE(f.observe(800, -0.8f, 100 * 100, ObstacleType::Blue, false));  // another
  EXPECT_EQ(f.size(), 2);
  EXPECT_FALSE(f.observe(std::nanf(""), 0, 1, ObstacleType::Red, false));
  LocalisationState s;
  f.publish(s);
  const float x0 = s.obstacles[0].x;
  f.predict({200, 0, 0});  // we walked 200 mm forward
  f.publish(s);
  EXPECT_NEAR(s.obstacles[0].x, x0 - 200, 1e-3f);
  for (int i = 0; i < 25; ++i) f.predict({});
  EXPECT_EQ(f.size(), 0);
}

TEST(LocalisationConfig, BadValuesNameTheKey) {
  namespace po = boost::program_options;
  po::options_description desc;
  addLocalisationOptions(desc);
  auto parse = [&](std::vector<std::string> args) {
    po::variables_map vm;
    po::store(po::command_line_parser(args).options(desc).run(), vm);
    return localisationConfig(vm);
  };
  EXPECT_TRUE(parse({}).fullCovariance);
  EXPECT_FALSE(parse({"--localisation.filter=Diagonal"}).fullCovariance);
  try {
    parse({"--localisation.filter=Kalman"});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("localisation.filter"), std::string::npos);
  }
  try {
    parse({"--localisation.pf.collapse=-1"});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("localisation.pf.collapse"), std::string::npos);
  }
  EXPECT_THROW(parse({"--localisation.opponentgoal=Red"}), std::invalid_argument);
  EXPECT_THROW(parse({"--localisation.twopost.far=1000"}), std::invalid_argument);
  try {
    parse({"--localisation.kidnapresume=3.5"});  // above the threshold: it would never start
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("localisation.kidnapresume"), std::string::npos);
  }
  EXPECT_EQ(parse({"--localisation.playmargin=0"}).playMarginMm, 0);
}
