// §6.13 click counting: the 180 ms (18 cycle) release window, the 3 s hold, the bumper modifier.
#include <gtest/gtest.h>

#include <vector>

#include "core/ButtonGestures.hpp"

using libagent::ButtonGestures;
using libagent::Gesture;

namespace {
// Feeds `pattern` (1 = pressed) then enough release to end any gesture; returns the gestures.
std::vector<Gesture> feed(ButtonGestures& g, const std::vector<int>& pattern, bool bumperAll = false) {
  std::vector<Gesture> out;
  for (int p : pattern) {
    const Gesture x = g.update(p != 0, bumperAll);
    if (x.kind != Gesture::None) out.push_back(x);
  }
  for (int i = 0; i < 40; ++i) {
    const Gesture x = g.update(false, false);
    if (x.kind != Gesture::None) out.push_back(x);
  }
  return out;
}

std::vector<int> taps(int n, int pressed, int released) {
  std::vector<int> v;
  for (int i = 0; i < n; ++i) {
    v.insert(v.end(), static_cast<std::size_t>(pressed), 1);
    if (i + 1 < n) v.insert(v.end(), static_cast<std::size_t>(released), 0);
  }
  return v;
}
}  // namespace

TEST(ButtonGestures, CountsTapsOfABurst) {
  for (int n = 1; n <= 6; ++n) {
    ButtonGestures g(18, 300);
    const auto out = feed(g, taps(n, 3, 5));
    ASSERT_EQ(out.size(), 1u) << n;
    EXPECT_EQ(out[0].kind, Gesture::Click);
    EXPECT_EQ(out[0].clicks, n);
    EXPECT_FALSE(out[0].bumper);
  }
}

TEST(ButtonGestures, ReleaseOf18CyclesJoinsTapsButLongerSplitsThem) {
  ButtonGestures joined(18, 300);
  auto out = feed(joined, taps(2, 2, 18));  // released exactly 180 ms: not "exceeding"
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].clicks, 2);

  ButtonGestures split(18, 300);
  out = feed(split, taps(2, 2, 19));  // 190 ms: the first click ended
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].clicks, 1);
  EXPECT_EQ(out[1].clicks, 1);
}

TEST(ButtonGestures, ClickEndsOnThe19thReleasedCycle) {
  ButtonGestures g(18, 300);
  g.update(true, false);
  for (int i = 1; i <= 18; ++i) EXPECT_EQ(g.update(false, false).kind, Gesture::None) << i;
  const Gesture x = g.update(false, false);
  EXPECT_EQ(x.kind, Gesture::Click);
  EXPECT_EQ(x.clicks, 1);
}

TEST(ButtonGestures, BumperDuringAnyPartOfTheGestureIsTheModifier) {
  ButtonGestures g(18, 300);
  std::vector<Gesture> out;
  const auto pattern = taps(3, 3, 5);
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    const Gesture x = g.update(pattern[i] != 0, i == 4);  // bumper for one cycle only
    if (x.kind != Gesture::None) out.push_back(x);
  }
  for (int i = 0; i < 30; ++i) {
    const Gesture x = g.update(false, false);
    if (x.kind != Gesture::None) out.push_back(x);
  }
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].clicks, 3);
  EXPECT_TRUE(out[0].bumper);
  // The modifier does not leak into the next gesture.
  out = feed(g, taps(2, 3, 5));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_FALSE(out[0].bumper);
}

TEST(ButtonGestures, HoldLongerThan300CyclesFiresOnceAndIsNotAClick) {
  ButtonGestures g(18, 300);
  std::vector<int> held(300, 1);
  auto out = feed(g, held);
  EXPECT_TRUE(out.size() == 1u && out[0].clicks == 1 && out[0].kind == Gesture::Click)
      << "a 3 s press is not yet a hold";

  ButtonGestures h(18, 300);
  std::vector<int> longer(800, 1);
  out = feed(h, longer, /*bumper=*/true);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].kind, Gesture::Hold);
  EXPECT_TRUE(out[0].bumper);
}

TEST(ButtonGestures, HoldFiresWhileStillPressed) {
  ButtonGestures g(18, 300);
  for (int i = 0; i < 300; ++i) EXPECT_EQ(g.update(true, false).kind, Gesture::None);
  EXPECT_EQ(g.update(true, false).kind, Gesture::Hold);
}
