"""Robot avoidance (report §7.6.6), three kinds:
 - the supporter near another robot does not move (no pushing penalty for a robot that need
   not chase the ball);
 - in READY, side-step away from what the sonar sees (a robot on the left: step right);
 - the striker rotates away from a robot ahead and keeps walking forwards, but only while the
   ball is within ~20 deg of straight ahead (the ball comes first; shoulders may scrape).
runswift adds Unstick: a striker that has walked into a robot it sees right ahead for
BLOCKED_S without getting anywhere side-steps back and away from it for ESCAPE_S (in the 3 v 3
self-play two robots pushed into each other for 18 s until one fell, issue 14).
"""
import math

from command import Body

NEAR_M = 0.45          # sonar echo this close counts as a robot in the way
NEAR_MM = 450
BALL_GATE = math.radians(20)   # §7.6.6 "approximately 20 degrees"
ROTATE = 0.15                  # rad/step of turn away
UNSTICK = True
MAX_BACK = 25                  # mm/step: FastWalk's backward limit
MAX_SIDE = 30                  # mm/step: its sideways limit
CONTACT_MM = 350               # a robot seen (vision, not sonar: goal posts echo too) this close
CONTACT_ANGLE = math.radians(50)    # and within this of straight ahead is in contact
BLOCKED_S = 2.5                # walking into it this long
BLOCKED_MOVED_MM = 150         # ... while moving less than this
ESCAPE_S = 2.0                 # then side-step back and away this long


def robot_ahead(world, within_mm=NEAR_MM, half_angle=math.radians(35)):
    """The nearest tracked robot ahead (robot-relative (x, y)), else None; sonar counts too."""
    best = None
    for ox, oy in world.obstacles:
        d = math.hypot(ox, oy)
        if d < within_mm and abs(math.atan2(oy, ox)) < half_angle and (best is None or d < math.hypot(*best)):
            best = (ox, oy)
    left, right = world.sonar
    if best is None and min(left, right) < NEAR_M:
        best = (min(left, right) * 1000, 100.0 if left < right else -100.0)
    return best


def supporter_blocked(world):
    return robot_ahead(world, within_mm=500, half_angle=math.radians(60)) is not None


def ready_sidestep(world, body):
    """READY: step sideways away from a sonar echo, else the body unchanged."""
    left, right = world.sonar
    if min(left, right) >= NEAR_M or body.action == "STAND":
        return body
    return Body("WALK", 0.0, -30.0 if left < right else 30.0, 0.0)


def striker_avoid(world, body, ball_heading):
    """Rotate away from a robot ahead while walking on (only if the ball is nearly ahead)."""
    if body.action not in ("WALK", "FAST") or abs(ball_heading) > BALL_GATE:
        return body
    r = robot_ahead(world)
    if r is None:
        return body
    away = -ROTATE if r[1] > 0 else ROTATE
    return Body(body.action, max(body.forward, 40.0), body.left, body.turn + away, body.power)


class Unstick:
    """Get out of a pushing match (see the module's doc); tick() returns the body to walk."""

    def __init__(self):
        self.since = None        # (time, pose) the contact began
        self.escape_until = 0.0
        self.escape_left = 0.0
        self.state = "free"

    def _contact(self, world):
        best = None
        for ox, oy in world.obstacles:
            d = math.hypot(ox, oy)
            if d < CONTACT_MM and abs(math.atan2(oy, ox)) < CONTACT_ANGLE and (best is None or d < math.hypot(*best)):
                best = (ox, oy)
        return best

    def tick(self, world, body):
        if not UNSTICK:
            return body
        if world.now_s < self.escape_until:
            self.state = "escape"
            return Body("WALK", -MAX_BACK, self.escape_left, 0.0)
        r = self._contact(world)
        pushing = r is not None and body.action in ("WALK", "FAST") and body.forward > 0
        if not pushing:
            self.since = None
            self.state = "free"
            return body
        if self.since is None or math.dist(world.pose[:2], self.since[1]) > BLOCKED_MOVED_MM:
            self.since = (world.now_s, tuple(world.pose[:2]))
        self.state = "contact"
        if world.now_s - self.since[0] > BLOCKED_S:
            self.since = None
            self.escape_until = world.now_s + ESCAPE_S
            self.escape_left = -MAX_SIDE if r[1] > 0 else MAX_SIDE
            self.state = "escape"
            return Body("WALK", -MAX_BACK, self.escape_left, 0.0)
        return body
