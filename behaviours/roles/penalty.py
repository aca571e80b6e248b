"""The penalty shooter (report §7.6.7), four steps:
 1. a forward kick with minimal power, so the ball moves about 1 m (the kick is not accurate
    enough to aim at a post from the penalty spot, and it may draw a premature dive);
 2. walk to the ball;
 3. at the ball, scan for the keeper;
 4. shoot to the side of the goal the keeper is not on.
"""
import math

from command import Body, Head
from skills.approach_kick import ApproachKick
from skills.ball import BallSkill, L_NONE

FIRST_POWER = 0.25       # "minimal power so that it moves approximately 1M"
SCAN_S = 2.0
AIM_Y_MM = 450           # inside the post (GOAL_POST_Y 700)


class PenaltyShooter:
    def __init__(self):
        self.ball = BallSkill(localise=L_NONE, move_body=False)
        self.kick = ApproachKick()
        self.step = 1
        self.scan_start = None
        self.keeper_y = 0.0

    def tick(self, world):
        cmd = self.ball.tick(world)
        f = world.field
        if self.step == 1:
            cmd.body = self.kick.tick(world, (f.GOAL_LINE_X, 0.0), careful=False, power=FIRST_POWER,
                                      kick_mask=("forward",))
            if self.kick.kicks > 0:
                self.step = 2
        elif self.step == 2:
            if self.ball.ball_lost(world):
                return cmd
            d = math.hypot(*world.ball.rr)
            if d < 350:
                self.step, self.scan_start = 3, world.now_s
                self.kick = ApproachKick()
            cmd.body = self.kick.goto.tick(world, (*_behind(world), 0.0))
        elif self.step == 3:
            # Look at the goal and remember where the keeper (the robot in front of it) is.
            t = world.now_s - self.scan_start
            cmd.head = Head(0.5 * math.sin(t * 2.5), -0.1, 0.4, 0.4)
            cmd.camera = "top"
            keepers = [o for o in world.obstacles if o[0] > 1000]
            if keepers:
                self.keeper_y = sum(o[1] for o in keepers) / len(keepers)
            cmd.body = Body("STAND")
            if t > SCAN_S:
                self.step = 4
        else:
            side = -1.0 if self.keeper_y > 0 else 1.0
            cmd.body = self.kick.tick(world, (f.GOAL_LINE_X, side * AIM_Y_MM), accuracy=math.radians(5))
        return cmd


def _behind(world):
    from geometry import to_field
    bx, by = to_field(world.pose, *world.ball.rr)
    return (bx - 250.0, by)
