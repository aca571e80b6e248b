"""The striker (report §7.6.2): a wrapper round Approach Ball and Kick whose playbook picks the
skill's parameters for the situation:
 - Defensive and Quick: in our half with a heading within +-70 deg: careful=False (only -90, 0
   and 90 deg kicks exist, so 70 leaves a 20 deg buffer against kicking it out). 2010 kicked
   at 40% power here; runswift's kick sends the ball ~0.3 m at 0.4 and 0.5 m at 0.5
   (utils/motion/README.md), which cleared nothing in the simulator, so it kicks at full power;
 - Defensive and Slow: in our half facing further round: the default line-up with low
   accuracy and certainty, so it is quick;
 - Close to Enemy Goal: within 0.75 m of the goal and facing it: dribble ("scored us 4 goals");
 - Enemy Close: a robot right in front: dribble, to take the initiative;
 - Default: line up and kick with the default parameters.
The ball skill keeps the head on the ball throughout; robot avoidance (§7.6.6) biases the walk.
"""
import math

from command import Command
from geometry import dist, to_field
from roles.avoidance import robot_ahead, striker_avoid
from skills.approach_kick import ApproachKick, dribble
from skills.ball import BallSkill, L_MEDIUM

DEFENSIVE_HEADING = math.radians(70)
CLOSE_TO_GOAL_MM = 750
FACING_GOAL = math.radians(45)
ENEMY_CLOSE_MM = 350
DEFENSIVE_POWER = 1.0
DRIBBLE_NEAR_MM = 500       # the dribble at the goal starts with the robot this near the ball
DRIBBLE_KEEP_MM = 300       # and goes on until the ball is this much further out


class Striker:
    def __init__(self):
        self.ball = BallSkill(localise=L_MEDIUM)
        self.kick = ApproachKick()
        self.play = "default"

    def goal(self, world):
        return (world.field.GOAL_LINE_X, 0.0)

    def choose_play(self, world, ball):
        heading = world.pose[2]
        goal = self.goal(world)
        to_goal = math.atan2(goal[1] - world.pose[1], goal[0] - world.pose[0])
        facing_goal = abs(math.remainder(to_goal - heading, 2 * math.pi)) < FACING_GOAL
        d_ball = math.hypot(*world.ball.rr)
        if dist(ball, goal) < CLOSE_TO_GOAL_MM and facing_goal and d_ball < DRIBBLE_NEAR_MM:
            return "dribble_goal"
        # Hysteresis: dribble() turns the robot round behind the ball, which takes it off
        # "facing the goal"; without this the play flipped between dribble and line-up every
        # second (seeds 15 and 19: 30 s near a ball that had stopped in front of the goal).
        if self.play == "dribble_goal" and dist(ball, goal) < CLOSE_TO_GOAL_MM + DRIBBLE_KEEP_MM \
                and d_ball < DRIBBLE_NEAR_MM + DRIBBLE_KEEP_MM:
            return "dribble_goal"
        ahead = robot_ahead(world, within_mm=ENEMY_CLOSE_MM)
        if ahead is not None and math.hypot(*world.ball.rr) < 500:
            return "dribble_enemy"
        if ball[0] < 0:
            return "defensive_quick" if abs(heading) < DEFENSIVE_HEADING else "defensive_slow"
        return "default"

    def tick(self, world):
        cmd = self.ball.tick(world)      # head (and a search turn while the ball is lost)
        if self.ball.ball_gone(world) or (self.ball.ball_lost(world) and self.ball.state == "scan"):
            return cmd
        ball = to_field(world.pose, *world.ball.rr)
        goal = self.goal(world)
        to_goal = math.atan2(goal[1] - ball[1], goal[0] - ball[0])
        self.play = self.choose_play(world, ball)
        if self.play.startswith("dribble"):
            body = dribble(world, world.ball.rr, to_goal)
        elif self.play == "defensive_quick":
            body = self.kick.tick(world, goal, careful=False, power=DEFENSIVE_POWER)
        elif self.play == "defensive_slow":
            body = self.kick.tick(world, goal, accuracy=math.radians(25), certainty=1500)
        else:
            body = self.kick.tick(world, goal, accuracy=math.radians(10))
        ball_heading = math.atan2(world.ball.rr[1], world.ball.rr[0])
        cmd.body = striker_avoid(world, body, ball_heading)
        return cmd


def as_command(body, head_cmd):
    c = Command(body=body, head=head_cmd.head, camera=head_cmd.camera)
    return c
