"""READY positions and the kick-off openings (report §7.6.5).

READY: every robot walks to a legal kick-off position in our own half; only the kicking team's
striker goes into the centre circle, next to the ball. The openings:
 - forward: line up directly behind the ball, then a forward kick at 50% power (quick; against
   a team rushing forward it puts the ball behind them);
 - angled: 200 mm behind and to the left of the ball, facing 45 deg to it; after a look at the
   opponents, forward kick to the right if they are on the left, else a side kick up the left;
 - side: a side kick to a supporter placed on one wing (the 2010 kick varied, so the ball
   sometimes went out and came back 1 m behind us).
"""
import math

from command import Body

OPENING = "forward"
KICKOFF_POWER = 0.5          # §7.6.5 forward kick "with 50 percent power"
ANGLED_BACK_MM = 200         # §7.6.5 "approximately 200mm to the back and left"


def ready_position(world, role):
    """(x, y, theta) field position for READY."""
    f = world.field
    kicking = world.game.kickoff_ours
    circle = f.CENTER_CIRCLE_RADIUS
    if role == "goalie":
        return (-f.GOAL_LINE_X + 300, 0.0, 0.0)
    if role == "striker":
        if kicking:
            if OPENING == "angled":
                return (-ANGLED_BACK_MM, ANGLED_BACK_MM, -math.pi / 4)
            return (-180.0, 0.0, 0.0)           # behind the ball for a forward kick
        return (-circle - 300.0, 0.0, 0.0)       # outside the centre circle when they kick
    if role == "supporter":
        return (-1200.0, -1000.0 if OPENING != "side" else -1400.0, 0.0)
    return (-1800.0, 900.0, 0.0)                 # a defender


def opening_target(world):
    """Where the kick-off sends the ball."""
    f = world.field
    if OPENING == "angled":
        mean_y = sum(o[1] for o in world.obstacles) / len(world.obstacles) if world.obstacles else 0.0
        return (f.GOAL_LINE_X, -f.SIDE_LINE_Y if mean_y > 0 else f.SIDE_LINE_Y)
    if OPENING == "side":
        return (0.0, -1400.0)
    return (f.GOAL_LINE_X, 0.0)


def legal(world, pos, role):
    """True if pos is a legal READY position for this robot (own half; the centre circle only
    for the kicking team's striker)."""
    f = world.field
    if pos[0] > 0 or abs(pos[1]) > f.SIDE_LINE_Y or pos[0] < -f.GOAL_LINE_X:
        return False
    in_circle = math.hypot(pos[0], pos[1]) < f.CENTER_CIRCLE_RADIUS
    return not in_circle or (role == "striker" and world.game.kickoff_ours)


def stand_body():
    return Body("STAND")
