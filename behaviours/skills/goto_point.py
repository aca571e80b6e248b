"""GotoPoint (report §7.5.1): walk to a field point and heading.

Two states with hysteresis: A (closer than 600 mm) walks omni-directionally, turning to the
final heading while side-stepping the last steps; B (further than 1500 mm) turns to face the
target and walks straight at it as fast as possible. Between the two the state stays as it
was. `force_a` keeps state A all the way (the goalie: it always faces the right way).

2010 used Aldebaran's walk in state A for its side step; AL needs NaoQi, so state A is
runswift's configured omni-directional walk (WALK) and state B FastWalk (FAST).
"""
import math

from command import Body
from geometry import clamp, normalise, to_relative

CLOSE_MM = 600      # §7.5.1: state A below this
FAR_MM = 1500       # §7.5.1: state B above this
MAX_FORWARD = 80    # mm/step, FastWalkConfig.maxForwardMm (issue 16: 80 with the 24 mm lift,
                    # no fall in 300 s of random walking on 10 varied robots, realistic profile)
MAX_BACKWARD = 25   # mm/step
MAX_LEFT = 30       # mm/step
MAX_TURN = 0.35     # rad/step
ARRIVED_MM = 80
ARRIVED_RAD = math.radians(8)


class GotoPoint:
    def __init__(self, force_a=False):
        self.force_a = force_a
        self.state = "A"
        self.arrived = False

    def tick(self, world, target):
        """Body for this cycle towards target (x, y, theta); theta None: any heading."""
        x, y = target[0], target[1]
        rx, ry = to_relative(world.pose, x, y)
        d = math.hypot(rx, ry)
        if self.force_a or d < CLOSE_MM:
            self.state = "A"
        elif d > FAR_MM:
            self.state = "B"
        final = target[2] if len(target) > 2 and target[2] is not None else None
        if self.state == "B":
            return self._far(rx, ry, d)
        return self._close(world, rx, ry, d, final)

    def _far(self, rx, ry, d):
        self.arrived = False
        err = math.atan2(ry, rx)
        turn = clamp(0.8 * err, -MAX_TURN, MAX_TURN)
        # Walk forward only once roughly facing the target; a big turn first (§7.5.1 state B).
        forward = MAX_FORWARD * max(0.0, math.cos(err)) if abs(err) < math.radians(60) else 0.0
        return Body("FAST", forward, 0.0, turn)

    def _close(self, world, rx, ry, d, final):
        if final is None:
            herr = math.atan2(ry, rx) if d > ARRIVED_MM else 0.0
        else:
            herr = normalise(final - world.pose[2])
        self.arrived = d < ARRIVED_MM and abs(herr) < ARRIVED_RAD
        if self.arrived:
            return Body("STAND")
        # Proportional steps: half the remaining error per step, within the walk's limits.
        forward = clamp(0.5 * rx, -MAX_BACKWARD, MAX_FORWARD)
        left = clamp(0.5 * ry, -MAX_LEFT, MAX_LEFT)
        turn = clamp(0.6 * herr, -MAX_TURN, MAX_TURN)
        return Body("WALK", forward, left, turn)
