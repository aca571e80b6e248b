"""Robot avoidance (report §7.6.6), three kinds:
 - the supporter near another robot does not move (no pushing penalty for a robot that need
   not chase the ball);
 - in READY, side-step away from what the sonar sees (a robot on the left: step right);
 - the striker rotates away from a robot ahead and keeps walking forwards, but only while the
   ball is within ~20 deg of straight ahead (the ball comes first; shoulders may scrape).
"""
import math

from command import Body

NEAR_M = 0.45          # sonar echo this close counts as a robot in the way
NEAR_MM = 450
BALL_GATE = math.radians(20)   # §7.6.6 "approximately 20 degrees"
ROTATE = 0.15                  # rad/step of turn away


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
