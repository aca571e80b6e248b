"""The supporter (report §7.6.3): face the ball when it is visible, never step back into our
goal box, and stay about 1 m behind and 1 m to the side of the ball, on the side away from it
(ball on the left: support from the right), so the striker is not obstructed and the
supporter can take over a lost ball. It does not move when another robot is near (§7.6.6).
The report's suggested improvement, supporting from further back, is BEHIND_MM."""
import math

from command import Body
from geometry import clamp, to_field
from roles.avoidance import supporter_blocked
from skills.ball import BallSkill, L_RARE
from skills.goto_point import GotoPoint

BEHIND_MM = 1000
SIDE_MM = 1000


def support_point(world, ball):
    f = world.field
    side = -1.0 if ball[1] > 0 else 1.0
    x = ball[0] - BEHIND_MM
    y = ball[1] + side * SIDE_MM
    # Never in our goal box, and on the field.
    x = clamp(x, -f.GOAL_LINE_X + 200, f.GOAL_LINE_X - 200)
    y = clamp(y, -f.SIDE_LINE_Y + 200, f.SIDE_LINE_Y - 200)
    if x < -f.GOAL_BOX_X + 150 and abs(y) < f.GOAL_BOX_Y + 150:
        x = -f.GOAL_BOX_X + 150
    return (x, y)


class Supporter:
    def __init__(self):
        self.ball = BallSkill(localise=L_RARE, use_team_ball=True)
        self.goto = GotoPoint()

    def tick(self, world):
        cmd = self.ball.tick(world)
        if self.ball.ball_lost(world) and world.team_ball is None:
            return cmd
        if not self.ball.ball_lost(world):
            ball = to_field(world.pose, *world.ball.rr)
        else:
            ball = world.team_ball[:2]
        p = support_point(world, ball)
        face = math.atan2(ball[1] - p[1], ball[0] - p[0])
        body = self.goto.tick(world, (p[0], p[1], face))
        if supporter_blocked(world):
            body = Body("STAND")
        cmd.body = body
        return cmd
