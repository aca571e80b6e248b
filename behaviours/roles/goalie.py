"""The goalie (report §7.6.4): patrol and intercept, and, unlike 2010, part of team play.

Patrol: on the penalty-box line, facing the opposition goal, on the line from the ball to the
centre of our goal (GotoPoint's always-face mode, §7.5.1). Intercept: when the ball passes
x = -800 mm (the report's "y = -800", its field frame) or is within 400 mm, and no team-mate
is within a metre of it, leave the box, go to the ball as fast as possible and clear it: a
forward kick towards the goal line when the ball is outside the box's width and the goalie
faces up-field, else the quickest clearing kick. Back to patrol when the ball is more than
600 mm away and in the other half, or a team-mate is within a metre of it.

Penalty shoot-out (the GameController's PENALTYSHOOT phase, or behaviour.skill=PenaltyKeeper):
patrol only, clearing a ball that comes into the box.

Team play: the election (roles/team.py) counts the goalie only for balls behind x = -800, so
when it intercepts, the field players see it as the striker and support instead.
"""
import math

from command import Body
from geometry import clamp, dist, to_field
from skills.approach_kick import ApproachKick
from skills.ball import BallSkill, L_MEDIUM
from skills.goto_point import GotoPoint

INTERCEPT_LINE_X = -800.0
INTERCEPT_NEAR_MM = 400.0
MATE_NEAR_MM = 1000.0
PATROL_AGAIN_MM = 600.0


class Goalie:
    def __init__(self, shootout=False):
        self.shootout = shootout     # the keeper of a penalty shoot-out (PenaltyKeeper)
        self.ball = BallSkill(localise=L_MEDIUM, full_scan=True)
        self.goto = GotoPoint(force_a=True)
        self.kick = ApproachKick()
        self.state = "patrol"

    def patrol_point(self, world, ball):
        f = world.field
        gx, gy = -f.GOAL_LINE_X, 0.0
        line_x = -f.GOAL_BOX_X
        if ball is None or ball[0] <= line_x + 50:
            # The ball level with the box line or behind it: stand in the goal mouth's middle.
            y = 0.0 if ball is None else clamp(ball[1], -f.GOAL_POST_Y, f.GOAL_POST_Y)
            return (line_x, y)
        t = (line_x - gx) / (ball[0] - gx)
        y = gy + t * (ball[1] - gy)
        return (line_x, clamp(y, -f.GOAL_BOX_Y + 100, f.GOAL_BOX_Y - 100))

    def mate_near_ball(self, world, ball):
        for m in world.mates:
            if m.penalised or m.ball_age_s < 0 or m.ball_age_s > 3:
                continue
            if m.ball_distance < MATE_NEAR_MM:
                return True
        return False

    def update_state(self, world, ball, striker_is_me, shootout=False):
        d = math.hypot(*world.ball.rr)
        if shootout:
            # A penalty shoot-out: the keeper stays in its box and clears only a ball that
            # comes into it (going out to the ball on the penalty mark would leave the goal
            # empty and, in the rules, the box).
            f = world.field
            inside = ball[0] < -f.GOAL_BOX_X and abs(ball[1]) < f.GOAL_BOX_Y
            self.state = "intercept" if inside else "patrol"
            return
        if self.state == "patrol":
            if (ball[0] < INTERCEPT_LINE_X or d < INTERCEPT_NEAR_MM) and not self.mate_near_ball(world, ball):
                if striker_is_me in (None, True) or d < INTERCEPT_NEAR_MM:
                    self.state = "intercept"
        else:
            if (d > PATROL_AGAIN_MM and ball[0] > 0) or self.mate_near_ball(world, ball) or striker_is_me is False:
                if d >= INTERCEPT_NEAR_MM:
                    self.state = "patrol"

    def tick(self, world, striker_is_me=None, shootout=None):
        if shootout is None:
            shootout = self.shootout
        cmd = self.ball.tick(world)
        lost = self.ball.ball_lost(world)
        ball = None if lost else to_field(world.pose, *world.ball.rr)
        if ball is not None:
            self.update_state(world, ball, striker_is_me, shootout)
        elif self.state == "intercept":
            self.state = "patrol"
        if self.state == "intercept":
            f = world.field
            facing_up = abs(world.pose[2]) < math.radians(60)
            if abs(ball[1]) > f.GOAL_BOX_Y and facing_up:
                target = (f.GOAL_LINE_X, ball[1])        # up the wing, towards the goal line
            else:
                target = (f.GOAL_LINE_X, 0.0)
            cmd.body = self.kick.tick(world, target, careful=False, power=1.0)
            return cmd
        p = self.patrol_point(world, ball)
        body = self.goto.tick(world, (p[0], p[1], 0.0))
        cmd.body = body if not (self.goto.arrived) else Body("STAND")
        return cmd


class PenaltyKeeper(Goalie):
    """The goalie of a penalty shoot-out (behaviour.skill=PenaltyKeeper)."""

    def __init__(self):
        super().__init__(shootout=True)
