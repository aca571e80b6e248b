"""Approach Ball and Kick, "line up and kick" (report §7.5.3): walk to the ball, rotate about
it and kick it towards a target in field coordinates.

Parameters as the report's: can_kick (False walks into the ball: a basic dribble), kick_mask
(which kicks: "forward", "left", "right"), careful (False: no rotation about the ball, the
kick that sends it nearest the target from where the robot is), power, accuracy (rad: kick
when the kick's direction is within it of the target's; 1 deg recommended for accurate
kicks), foot_mask ("left", "right" or both for the forward kick), certainty (the position sd,
mm, localisation must be below before shooting).

Further than ~300 mm from the ball the robot approaches along a vector that leaves it ready
for a forward or a side kick: the goal-centre -> ball vector scaled to 300 mm gives three
points around the ball (A forward kick, B left side kick, C right side kick, Fig 7.3); it
walks to the nearest allowed one, then turns to face the ball.

The kick is runswift's KICK action (Appendix A.4): forward/left the ball's robot-relative
position, turn the direction to kick (0 forward, +-pi/2 sideways), power 0..1; KickGenerator
wants the ball at (135, +-60) for a forward kick and (40, +-130) for a side kick.
"""
import math

from command import Body
from geometry import clamp, dist, normalise, to_field
from skills.goto_point import GotoPoint, MAX_FORWARD, MAX_LEFT, MAX_TURN

APPROACH_MM = 300               # §7.5.3
# KickGenerator wants the ball at (135, +-60) for a forward kick; in the simulator's striker runs
# a ball at 138-140 mm went 1.7-1.8 m and one at 146-158 mm 0.2-0.3 m (the foot meets it past
# the swing's fastest point), so the spot is a little nearer and its tolerance tight.
SPOT = {"forward_left": (130, 60), "forward_right": (130, -60), "left": (40, 130), "right": (40, -130)}
KICK_TURN = {"forward": 0.0, "left": math.pi / 2, "right": -math.pi / 2}
SPOT_TOLERANCE_MM = (10, 20)    # how far off the spot the ball may be, (x, y)
KICK_FRAMES = 105               # a whole kick, frames: KickConfig's rock, lift, draw, kick and
                                # back again, 2 x (0.9 + 0.35 + 0.14) s + the swing, at 30 Hz
SEEN_TO_KICK = 3                # frames: a kick starts only on a ball seen this recently
SIDE_SEEN_TO_KICK = 90          # frames: a side kick, on the filtered ball (the spot is unseen)
SETTLE_FRAMES = 45              # the longest wait for the robot to come to rest before a kick
SETTLE_STILL_FRAMES = 9         # at rest: Motion has stood this long and the ball has kept still
SETTLE_STILL_MM = 4             #   relative to the robot, within this, over those frames
CLOSING_GAIN = 3.5              # mm/step per sqrt(mm): the last approach to the spot
CLOSING_DEADBAND_MM = 4         # no step for the last few mm: the walk's stop covers them
ROTATE_CLOSE_RAD = 0.35         # heading error under which the robot closes in on the spot
ROTATE_HOLD_MM = 100            # how far short of the spot it circles the ball when far off


class ApproachKick:
    def __init__(self):
        self.goto = GotoPoint()
        self.phase = "approach"
        self.kicking_frames = 0
        self.kicks = 0
        self.settle_frames = 0
        self.stand_frames = 0
        self.settle_seen = []    # the ball's robot-relative positions while standing
        self.kind_settling = None
        self.settled = False     # stood still at the spot: the next on-spot frame kicks

    def reset(self):
        """Another skill has the body: the next tick approaches afresh (a phase left over from
        before, "kick" or "settle", would otherwise fire a kick at wherever the ball is then)."""
        self.phase = "approach"
        self.settled = False
        self.goto = GotoPoint()

    def tick(self, world, target, can_kick=True, kick_mask=("forward", "left", "right"),
             careful=True, power=1.0, accuracy=math.radians(10), foot_mask=("left", "right"),
             certainty=None):
        ball_rr = world.ball.rr
        ball = to_field(world.pose, *ball_rr)
        to_target = math.atan2(target[1] - ball[1], target[0] - ball[0])
        d_ball = math.hypot(*ball_rr)

        if self.phase == "kick":
            # Keep asking for the kick until Motion runs it, then let it finish.
            self.kicking_frames += 1
            # KickGenerator holds its last pose while KICK is still asked for, so Motion goes on
            # reporting KICK: after the whole kick's time the skill lets go whatever Motion says.
            if (self.kicking_frames > 45 and world.action != "KICK") or self.kicking_frames > KICK_FRAMES:
                self.phase = "approach"
                self.kicks += 1
            else:
                return self._kick_body(world, ball_rr, self.kind, power)

        if self.phase == "settle":
            # Stop before the kick: a KICK asked for mid-stride starts after the walk's last
            # steps, which move the feet past the spot (in the simulator a ball asked for at
            # 131-137 mm went 0.2-0.3 m in most kicks). Motion reports STAND one frame after
            # the walk is asked to stop, while the body still coasts forward 30-40 mm: in 26
            # kicks of seeds 11-16 the robot moved on after the STAND, met the ball early in
            # the swing and sent it 0.5 m (median). So stand until the robot is at rest (Motion
            # standing, the ball still relative to it), then look again: still on the spot,
            # kick; moved, approach again.
            self.settle_frames += 1
            if world.action == "STAND":
                self.stand_frames += 1
                if world.ball.frames_since_seen == 0:
                    self.settle_seen = (self.settle_seen + [tuple(ball_rr)])[-SETTLE_STILL_FRAMES:]
            if not self._at_rest(self.kind_settling in ("left", "right")) and self.settle_frames < SETTLE_FRAMES:
                return Body("STAND")
            self.phase = "approach"
            self.settled = True

        if not can_kick:
            return self._dribble(world, ball_rr, to_target)

        kind = self._choose(world, ball, to_target, kick_mask, careful)
        spot = self._spot(kind, ball_rr, foot_mask)
        # The robot's heading that points `kind` at the target.
        want_heading = normalise(to_target - KICK_TURN[kind])
        if not careful:
            want_heading = world.pose[2]

        if d_ball > APPROACH_MM + 150:
            # §7.5.3: walk to the point of `kind` around the ball, facing the ball on arrival.
            # Careless, there is no rotation about the ball: the point is on the line from the
            # robot to the ball, so the robot walks straight at it.
            if careful:
                p = self._point(ball, to_target, kind)
            else:
                k = APPROACH_MM / d_ball
                p = (ball[0] + (world.pose[0] - ball[0]) * k, ball[1] + (world.pose[1] - ball[1]) * k)
            face = math.atan2(ball[1] - p[1], ball[0] - p[0])
            return self.goto.tick(world, (p[0], p[1], face))

        # Close: line the ball up on the kick spot while turning about it.
        herr = normalise(want_heading - world.pose[2])
        ex, ey = ball_rr[0] - spot[0], ball_rr[1] - spot[1]
        aligned = abs(herr) <= accuracy or not careful
        on_spot = abs(ex) < SPOT_TOLERANCE_MM[0] and abs(ey) < SPOT_TOLERANCE_MM[1]
        sure = certainty is None or max(world.pose_sd[0], world.pose_sd[1]) <= certainty
        # The side kicks' spot, (40, +-130), is beside the foot, where neither camera sees the
        # ball: there the filtered ball (odometry-updated, seen a moment ago) must do, or the
        # robot stands on the spot for ever (seed 9: 100 s beside a ball it could not see).
        side = kind in ("left", "right")
        seen = world.ball.frames_since_seen <= (SIDE_SEEN_TO_KICK if side else SEEN_TO_KICK)
        if not (aligned and on_spot):
            self.settled = False    # off the spot again: the next kick settles first too
        if aligned and on_spot and sure and seen and not self.settled:
            self.phase = "settle"
            self.kind_settling = kind
            self.settle_frames = 0
            self.stand_frames = 0
            self.settle_seen = []
            return Body("STAND")
        if aligned and on_spot and sure and seen:
            self.settled = False
            self.phase = "kick"
            self.kind = kind
            self.kicking_frames = 0
            return self._kick_body(world, ball_rr, kind, power)
        # Rotate about the ball: turn towards the wanted heading and side-step the other way so
        # the ball stays in front, while closing in on the spot.
        turn = clamp(0.5 * herr, -MAX_TURN * 0.6, MAX_TURN * 0.6)
        radius = max(150.0, math.hypot(*ball_rr))
        # Far off the heading, circle the ball at a distance instead of closing in: walking at
        # the ball while turning pushed it along the robot's heading (seed 13 drove a ball
        # from (-1205, 667) to (-1300, 1245), towards the side line, and lost it).
        hold = ROTATE_HOLD_MM * clamp((abs(herr) - ROTATE_CLOSE_RAD) / 0.5, 0.0, 1.0)
        forward = clamp(self._closing_speed(ex - hold), -25, MAX_FORWARD * 0.6)
        left = clamp(0.6 * ey - turn * radius * 0.5, -MAX_LEFT, MAX_LEFT)
        return Body("WALK", forward, left, turn)

    @staticmethod
    def _closing_speed(ex):
        """Forward step (mm/step) towards a spot ex mm ahead. FastWalk slows by 45 mm/step a
        second (FastWalkConfig.forwardDecel) at ~2.6 steps a second, so from f mm/step it goes
        on ~0.03 f^2 mm: with the old 0.6 ex the robot coasted 50-80 mm past the point where
        it stood and walked into the ball (seeds 11-16). f = k sqrt(ex) keeps the coast a
        fraction of what is left."""
        if ex <= 0:
            return 0.6 * ex          # backwards: FastWalk's backward steps are short anyway
        return CLOSING_GAIN * math.sqrt(max(ex - CLOSING_DEADBAND_MM, 0.0))

    def _at_rest(self, unseen_ok=False):
        """Motion has stood SETTLE_STILL_FRAMES and the ball, seen in most of them, kept still
        relative to the robot (unseen_ok: a side kick's ball, which the cameras do not see,
        needs only the stand)."""
        if self.stand_frames < SETTLE_STILL_FRAMES:
            return False
        if len(self.settle_seen) < SETTLE_STILL_FRAMES // 2:
            return unseen_ok and not self.settle_seen
        xs = [p[0] for p in self.settle_seen]
        ys = [p[1] for p in self.settle_seen]
        return max(xs) - min(xs) <= SETTLE_STILL_MM and max(ys) - min(ys) <= SETTLE_STILL_MM

    def _choose(self, world, ball, to_target, mask, careful):
        if careful:
            # The nearest of the three points whose kick is allowed (§7.5.3).
            best = min(mask, key=lambda k: dist(world.pose, self._point(ball, to_target, k)))
            return best
        # Careless: the kick whose direction from the present heading is nearest the target's.
        rel = normalise(to_target - world.pose[2])
        return min(mask, key=lambda k: abs(normalise(rel - KICK_TURN[k])))

    @staticmethod
    def _point(ball, to_target, kind):
        ux, uy = math.cos(to_target), math.sin(to_target)
        if kind == "forward":     # A: behind the ball
            return (ball[0] - APPROACH_MM * ux, ball[1] - APPROACH_MM * uy)
        if kind == "left":        # B: the ball on the robot's left, the target on its left
            return (ball[0] - APPROACH_MM * uy, ball[1] + APPROACH_MM * ux)
        return (ball[0] + APPROACH_MM * uy, ball[1] - APPROACH_MM * ux)   # C

    @staticmethod
    def _spot(kind, ball_rr, foot_mask):
        if kind == "forward":
            feet = [f for f in ("left", "right") if f in foot_mask] or ["left", "right"]
            foot = min(feet, key=lambda f: abs(ball_rr[1] - SPOT["forward_" + f][1]))
            return SPOT["forward_" + foot]
        return SPOT[kind]

    @staticmethod
    def _kick_body(world, ball_rr, kind, power):
        return Body("KICK", ball_rr[0], ball_rr[1], KICK_TURN[kind], clamp(power, 0.0, 1.0))

    def _dribble(self, world, ball_rr, to_target):
        return dribble(world, ball_rr, to_target)


def dribble(world, ball_rr, to_target):
    """Walk into the ball towards the target (§7.5.3 can_kick=False, §7.6.2 dribble): get
    behind it on the target line, then walk through it at full speed."""
    ball = to_field(world.pose, *ball_rr)
    herr = normalise(to_target - world.pose[2])
    by = ball_rr[1]
    if abs(herr) > math.radians(35) or abs(by) > 120 or ball_rr[0] < 0:
        # Off the line: go round to behind the ball first.
        behind = (ball[0] - 250 * math.cos(to_target), ball[1] - 250 * math.sin(to_target))
        g = GotoPoint(force_a=True)
        return g.tick(world, (behind[0], behind[1], to_target))
    return Body("WALK", MAX_FORWARD, clamp(0.5 * by, -MAX_LEFT, MAX_LEFT), clamp(0.5 * herr, -0.2, 0.2))
