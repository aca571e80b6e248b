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
 - Dribble Forward (runswift's addition, DRIBBLE_FIELD): the robot already behind the ball
   with respect to the goal and nothing in the way: walk the ball towards the goal instead of
   stopping to line up a kick. A kick moves the ball ~1.8 m but costs a line-up, a settle,
   the kick's 3.5 s and a search for the ball afterwards; FastWalk pushes it at ~330 mm/s;
 - Approach Behind (with Dribble Forward): far from the goal and not in front of the ball:
   approach the point behind it (the forward kick's), whence Dribble Forward starts;
 - Default: line up and kick with the default parameters.
The ball skill keeps the head on the ball throughout; robot avoidance (§7.6.6) biases the walk.
"""
import math

from command import Command
from geometry import dist, to_field
from roles.avoidance import Unstick, robot_ahead, striker_avoid
from skills.approach_kick import ApproachKick, dribble
from skills.ball import BallSkill, L_MEDIUM

DEFENSIVE_HEADING = math.radians(70)
CLOSE_TO_GOAL_MM = 750
FACING_GOAL = math.radians(45)
ENEMY_CLOSE_MM = 350
DEFENSIVE_POWER = 1.0
DRIBBLE_NEAR_MM = 500       # the dribble at the goal starts with the robot this near the ball
DRIBBLE_KEEP_MM = 300       # and goes on until the ball is this much further out
DRIBBLE_FIELD = True        # Dribble Forward on
DRIBBLE_BEHIND = math.radians(30)   # robot->ball within this of ball->goal: "behind the ball"
DRIBBLE_BEHIND_KEEP = math.radians(50)   # ... and stays a dribble while within this
DRIBBLE_START_MM = 1200     # the dribble starts with the ball this near
DRIBBLE_KEEP_FAR_MM = 1600  # and goes on while it is this near
DRIBBLE_CLEAR_MM = 1000     # no robot ahead this near: the path is clear
DRIBBLE_SIDE_MM = 250       # not with the ball this near a side line (pushed out)
DRIBBLE_APPROACH = math.radians(90)   # far from the goal and within this of behind the ball:
                            # approach the point behind it (forward kick only), whence the
                            # dribble starts, rather than the nearest of the three points
DRIBBLE_GLANCE = True       # Dribble Forward glances at the goal to keep localised
KICK_CERTAINTY = 5000       # no kick while localisation has not converged (the bridge's sd
                            # 1e4): seed 1 kicked the ball out over the side line so
KICK_LOOK = True            # after a kick, look where it sent the ball before scanning
KICK_LOOK_MM = 1500         #   this far along the kick's direction from the ball
KICK_LOOK_S = 5.0           #   for this long from the kick's start (the kick takes 3.5 s)
DRIBBLE_SHOOT_MM = 1800     # with the ball this near the goal, line up and kick instead: a
                            # pushed ball drifts off the line (seed 1: 400 mm in 1 m) and
                            # went past the post; a kick from here is accurate enough


class Striker:
    def __init__(self):
        self.ball = BallSkill(localise=L_MEDIUM)
        self.kick = ApproachKick()
        self.play = "default"
        self.unstick = Unstick()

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
        if DRIBBLE_FIELD and self._dribble_forward(world, ball, goal, d_ball):
            return "dribble_field"
        if self._dribble_approach(world, ball, goal):
            return "approach_behind"
        if ball[0] < 0:
            return "defensive_quick" if abs(heading) < DEFENSIVE_HEADING else "defensive_slow"
        return "default"

    def _dribble_forward(self, world, ball, goal, d_ball):
        """Behind the ball towards the goal, near it, and the way clear (with hysteresis: the
        dribble's side-steps take the robot a little off the line)."""
        keep = self.play == "dribble_field"
        to_goal = math.atan2(goal[1] - ball[1], goal[0] - ball[0])
        to_ball = math.atan2(ball[1] - world.pose[1], ball[0] - world.pose[0])
        behind = abs(math.remainder(to_goal - to_ball, 2 * math.pi))
        if behind > (DRIBBLE_BEHIND_KEEP if keep else DRIBBLE_BEHIND):
            return False
        if d_ball > (DRIBBLE_KEEP_FAR_MM if keep else DRIBBLE_START_MM) or world.ball.rr[0] < 0:
            return False
        if dist(ball, goal) < DRIBBLE_SHOOT_MM:
            return False
        if abs(ball[1]) > world.field.SIDE_LINE_Y - DRIBBLE_SIDE_MM:
            return False
        return robot_ahead(world, within_mm=DRIBBLE_CLEAR_MM) is None

    def _dribble_approach(self, world, ball, goal):
        """Dribble Forward ahead: the robot is not in front of the ball (the way to the point
        behind it does not cross it) and the ball far enough from the goal to be dribbled."""
        if not DRIBBLE_FIELD or dist(ball, goal) < DRIBBLE_SHOOT_MM:
            return False
        to_goal = math.atan2(goal[1] - ball[1], goal[0] - ball[0])
        to_ball = math.atan2(ball[1] - world.pose[1], ball[0] - world.pose[0])
        return abs(math.remainder(to_goal - to_ball, 2 * math.pi)) < DRIBBLE_APPROACH

    def tick(self, world):
        # Glance at the goal now and then while dribbling it on (skills/ball.py GLANCE_EVERY).
        self.ball.glance_at = self.goal(world) if DRIBBLE_GLANCE and self.play == "dribble_field" else None
        cmd = self.ball.tick(world)      # head (and a search turn while the ball is lost)
        if self.ball.ball_gone(world) or (self.ball.ball_lost(world) and self.ball.state == "scan"):
            return cmd
        ball = to_field(world.pose, *world.ball.rr)
        goal = self.goal(world)
        to_goal = math.atan2(goal[1] - ball[1], goal[0] - ball[0])
        # A kick under way plays to its end whatever the play would be now.
        if self.kick.phase != "kick":
            self.play = self.choose_play(world, ball)
        if self.play.startswith("dribble"):
            self.kick.reset()
            body = dribble(world, world.ball.rr, to_goal)
        elif self.play == "approach_behind":
            body = self.kick.tick(world, goal, kick_mask=("forward",), accuracy=math.radians(25),
                                  certainty=KICK_CERTAINTY)
        elif self.play == "defensive_quick":
            body = self.kick.tick(world, goal, careful=False, power=DEFENSIVE_POWER, certainty=KICK_CERTAINTY)
        elif self.play == "defensive_slow":
            body = self.kick.tick(world, goal, accuracy=math.radians(25), certainty=1500)
        else:
            body = self.kick.tick(world, goal, accuracy=math.radians(10), certainty=KICK_CERTAINTY)
        if KICK_LOOK and self.kick.phase == "kick" and self.kick.kicking_frames == 0:
            d = body.turn if body.action == "KICK" else 0.0
            rx, ry = world.ball.rr
            self.ball.expect_at(world, (rx + KICK_LOOK_MM * math.cos(d), ry + KICK_LOOK_MM * math.sin(d)), KICK_LOOK_S)
        ball_heading = math.atan2(world.ball.rr[1], world.ball.rr[0])
        cmd.body = self.unstick.tick(world, striker_avoid(world, body, ball_heading))
        return cmd


def as_command(body, head_cmd):
    c = Command(body=body, head=head_cmd.head, camera=head_cmd.camera)
    return c
