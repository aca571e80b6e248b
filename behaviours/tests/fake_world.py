"""A fake world in pure Python for the skill and role tests: one or more robots that move as
their walk commands say (FastWalk's ~4.66 steps/s: walk.scn's 32.6 cm/s at 70 mm/step), a ball
a kick sends off, perfect localisation and a ball seen when the head points near it.
Every body action and camera a skill returns is checked against the C++ names."""
import math
import random

from cpp_names import action_names, camera_names, field_constants, game_phases, game_states
from geometry import normalise, to_relative
from world import Ball, Game, Mate, WorldState

FIELD = field_constants()
ACTIONS = set(action_names())
CAMERAS = set(camera_names())
STATES = set(game_states())
PHASES = set(game_phases())
STEPS_PER_S = 4.66
DT = 1 / 30.0
HEAD_SPEED = 3.0          # rad/s
FOV_HALF = 0.6            # rad either side of the head's yaw in which the ball is seen
BODY_HIDES_MM = 100       # a ball centred closer is under the chest, between the feet: unseen
                          # (a dribbled ball rolls against the toes at ~110 mm and stays seen)


class SimRobot:
    def __init__(self, player, pose, skill):
        self.player = player
        self.pose = list(pose)
        self.skill = skill
        self.head = [0.0, 0.0]
        self.frames_since_seen = 10 ** 6
        self.action = "STAND"
        self.kick_frames = 0
        self.last = None
        self.ball_rr = (0.0, 0.0)


class FakeWorld:
    def __init__(self, ball=(0.0, 0.0), seed=1, state="PLAYING", kickoff_ours=True, noise_mm=0.0):
        self.ball = list(ball)
        self.ball_v = [0.0, 0.0]
        self.robots = []
        self.t = 0.0
        self.rng = random.Random(seed)
        self.game = Game(state=state, kickoff_ours=kickoff_ours, goalkeeper=1)
        self.noise_mm = noise_mm
        self.kicks = []           # (time, player, robot pose, ball position, direction)
        self.packets = {}         # player -> Mate as last "sent" (5 Hz)

    def add(self, player, pose, skill):
        r = SimRobot(player, pose, skill)
        self.robots.append(r)
        return r

    def world_for(self, r):
        rr = to_relative(r.pose, *self.ball)
        if self.noise_mm:
            rr = (rr[0] + self.rng.gauss(0, self.noise_mm), rr[1] + self.rng.gauss(0, self.noise_mm))
        bearing = math.atan2(rr[1], rr[0])
        # Seen when the head points near it, not too far, and not under the chest and feet.
        visible = abs(normalise(bearing - r.head[0])) < FOV_HALF and BODY_HIDES_MM < math.hypot(*rr) < 5000
        r.frames_since_seen = 0 if visible else r.frames_since_seen + 1
        r.ball_rr = rr
        mates = [m for p, m in self.packets.items() if p != r.player]
        return WorldState(now_s=self.t, player=r.player, pose=tuple(r.pose), pose_sd=(100.0, 100.0, 0.05),
                          ball=Ball(visible=visible, frames_since_seen=r.frames_since_seen, rr=rr,
                                    known=r.frames_since_seen < 150, pos=tuple(self.ball), sd=100.0),
                          team_ball=None, obstacles=[], sonar=(2.54, 2.54), head=tuple(r.head),
                          camera="top", game=self.game, mates=mates, action=r.action, field=FIELD)

    def check(self, cmd):
        assert cmd.body.action in ACTIONS, "body action %r is not a C++ ActionType" % cmd.body.action
        assert cmd.camera in CAMERAS, "camera %r is not a C++ camera" % cmd.camera

    def step(self):
        for r in self.robots:
            w = self.world_for(r)
            cmd = r.skill.tick(w)
            self.check(cmd)
            r.last = cmd
            self.apply(r, cmd)
        if int(self.t / DT) % 6 == 0:       # team packets at 5 Hz
            for r in self.robots:
                rr = r.ball_rr
                self.packets[r.player] = Mate(player=r.player, pose=tuple(r.pose), pose_sd=100.0,
                                              ball_distance=math.hypot(*rr), ball_heading=math.atan2(rr[1], rr[0]),
                                              ball_age_s=min(r.frames_since_seen, 10 ** 4) / 30.0,
                                              ball_pos=tuple(self.ball), action=r.action)
        # The ball rolls and slows (friction ~0.5/s as localisation's model).
        self.ball[0] += self.ball_v[0] * DT
        self.ball[1] += self.ball_v[1] * DT
        self.ball_v = [v * (1 - 0.8 * DT) for v in self.ball_v]
        self.t += DT

    def apply(self, r, cmd):
        # The head moves towards its target at a limited speed.
        for i, target in enumerate((cmd.head.yaw, cmd.head.pitch)):
            if cmd.head.relative:
                target = r.head[i] + target
            delta = max(-HEAD_SPEED * DT, min(HEAD_SPEED * DT, target - r.head[i]))
            r.head[i] += delta
        b = cmd.body
        if r.kick_frames > 0:             # a kick plays to its end
            r.kick_frames -= 1
            r.action = "KICK" if r.kick_frames > 0 else "STAND"
            return
        if b.action == "KICK":
            r.action = "KICK"
            r.kick_frames = 25
            rr = to_relative(r.pose, *self.ball)
            d = math.hypot(rr[0] - b.forward, rr[1] - b.left)
            direction = r.pose[2] + b.turn
            self.kicks.append((self.t, r.player, tuple(r.pose), tuple(self.ball), direction))
            if d < 80 and 0 < rr[0] < 250:
                speed = 600 + 1400 * b.power
                self.ball_v = [speed * math.cos(direction), speed * math.sin(direction)]
            return
        r.action = b.action
        if b.action in ("WALK", "FAST", "SLOW"):
            f, l, t = b.forward * STEPS_PER_S * DT, b.left * STEPS_PER_S * DT, b.turn * STEPS_PER_S * DT
            c, s = math.cos(r.pose[2]), math.sin(r.pose[2])
            r.pose[0] += c * f - s * l
            r.pose[1] += s * f + c * l
            r.pose[2] = normalise(r.pose[2] + t)
            # Walking into the ball pushes it (a dribble).
            rr = to_relative(r.pose, *self.ball)
            if 0 < rr[0] < 110 and abs(rr[1]) < 90 and f > 0:
                self.ball[0] += c * (110 - rr[0])
                self.ball[1] += s * (110 - rr[0])

    def run(self, seconds, until=None):
        n = int(seconds / DT)
        for _ in range(n):
            self.step()
            if until and until(self):
                return True
        return False

    def goal_scored(self):
        return self.ball[0] > FIELD.GOAL_LINE_X and abs(self.ball[1]) < FIELD.GOAL_POST_Y
