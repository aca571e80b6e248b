"""The ball skill: FindBall, TrackBall and Localise as one state machine (report §7.5.2,
Fig 7.2: Scan, LookAtBall, Track, Localise).

Parameters as the report's: localise (how un-localised the robot may be: L_WELL_DONE,
L_MEDIUM, L_RARE, L_NONE with their target standard deviations), move_body (whether the skill
may turn the body; it always owns the head), fast_scan (half an infinity sign with a fast body
turn), full_scan (the goalie's localise: sweep at once), use_team_ball.

The head scans four pitch levels (near the feet, in between, far, and high for distant posts),
each with its own yaw limits and camera; the high level only when un-localised. A ball unseen
for BALL_LOST_FRAMES frames (~20, §7.5.2) is lost: LookAtBall first looks at its last known
place (the ego or team ball, whichever has the lower variance), then the scan starts again.
"""
import math

from command import Body, Command, Head
from geometry import normalise, to_field, to_relative
from skills.head import aim, choose_camera

# §7.5.2 localisation targets, (sd x, sd y) mm.
L_WELL_DONE = (700, 650)
L_MEDIUM = (950, 700)
L_RARE = (1550, 1350)
L_NONE = None

BALL_LOST_FRAMES = 20      # §7.5.2 "~20"
BODY_LOST_FRAMES = 90      # the body keeps going for the ball this long (its filtered position)
LOOK_FRAMES = 30           # LookAtBall's time at the last known place, frames
AT_FEET_MM = 220           # a ball lost closer than this is under the robot's chest
AT_FEET_FRAMES = 120       # LookAtBall steps back from a ball lost at the feet this long
NEAR_SWEEP_YAW = 1.0       # rad: the head's sweep of the feet meanwhile
NEAR_SWEEP_FRAMES = 30     # frames a sweep from one side to the other
LOCALISE_FRAMES = 25       # a look towards the goals before the sweep
LOCALISE_MAX_FRAMES = 45   # the longest glance away from the ball
LOCALISE_EVERY = 150       # tracking frames between glances while un-localised
FRAME_S = 1 / 30.0
# Glances ahead while dribbling (issue 14): with the head down on the ball for a long dribble
# only the lines at the feet are seen and the pose drifts unnoticed (seed 14: 330 mm off in
# 2 s with sd 100, 900 mm and "not converged" 8 s later); the striker asks for a glance at
# the goal every GLANCE_EVERY tracking frames whatever the sd says. Level with the top camera
# (16.9 deg either side) a whole post is in view from 1.6 m (camera 480 mm up, posts 800 mm).
GLANCE_EVERY = 75          # frames of tracking between glances (2.5 s)
GLANCE_FRAMES = 18         # a glance's length (the head needs ~0.3 s up and back)
GLANCE_PITCH = 0.0
# Not converged (the bridge's sd 1e4) at the ball, the kick is held (striker KICK_CERTAINTY):
# localising is then the only way on, so the sweep starts at once, often, and long (seed 14
# stood 24 s at the ball with a glance every 5 s of at most 1.5 s toward where the goal was
# thought to be).
UNCONVERGED_SD = 5000
UNCONVERGED_NEAR_MM = 600
UNCONVERGED_EVERY = 30     # tracking frames between sweeps
UNCONVERGED_FRAMES = 105   # a sweep's length (3.5 s)
TURN_RATE = 1.6            # rad/s, FastWalk's turn at 0.35 rad/step (walk-turn.scn: 92.6 deg/s)

# (pitch rad, yaw limit rad, camera): near the feet, in between, far, high (posts). The first
# three overlap on the ground (camera 480 mm up, 16.9 deg either side of the optical axis):
# near 0.08-0.46 m, in between 0.43-1.9 m, far beyond 1.6 m. The old in-between level (bottom
# camera at 0.15) ended at 0.78 m and the far one began at 1.6: a ball 0.8-1.6 m away was in no
# level of the scan (seed 14 scanned 60 s for a ball 1.25 m away).
LEVELS = [(0.40, 1.0, "bottom"), (-0.15, 1.6, "bottom"), (0.0, 2.0, "top"), (-0.35, 2.0, "top")]
SCAN_YAW_SPEED = 0.4       # fraction of HeadYaw's top speed (0.25 took 8 s a scan: 20 s to find a ball behind)


class BallSkill:
    def __init__(self, localise=L_MEDIUM, move_body=True, fast_scan=False, full_scan=False,
                 use_team_ball=False):
        self.localise_level = localise
        self.move_body = move_body
        self.fast_scan = fast_scan
        self.full_scan = full_scan
        self.use_team_ball = use_team_ball
        self.state = "scan"
        self.frames_in_state = 0
        self.level = 0
        self.direction = 1          # the scan's yaw direction
        self.scans_done = 0
        self.turn_until = 0.0       # a timed body turn (§7.5.2: "turning is performed based on timing")
        self.turn_sign = 1
        self.camera = "bottom"
        self.turning_to_look = False
        self.expect = None          # (field (x, y) where the ball should be, until_s)
        self.glance_at = None       # field (x, y) to glance at now and then (set by the role)

    def expect_at(self, world, rr, seconds):
        """A hint of where a lost ball has gone (robot-relative, mm): the striker's kick sent it
        that way. LookAtBall looks there first instead of at the filtered ball, which stays
        where the ball was when last seen, at the feet (in the simulator a kicked ball was found
        again 1-3 s after the kick by the scan)."""
        self.expect = (to_field(world.pose, *rr), world.now_s + seconds)

    # -- what the robot knows --------------------------------------------------------------
    def ball_lost(self, world):
        return world.ball.frames_since_seen > BALL_LOST_FRAMES

    def ball_gone(self, world):
        """Lost for the body too: not seen for BODY_LOST_FRAMES (a glance up to localise or a
        moment out of view leaves the filtered ball good enough to walk on)."""
        return world.ball.frames_since_seen > BODY_LOST_FRAMES

    def localised(self, world):
        if self.localise_level is None:
            return True
        return world.pose_sd[0] <= self.localise_level[0] and world.pose_sd[1] <= self.localise_level[1]

    def last_known(self, world):
        """Robot-relative (x, y) of the last known ball, or None."""
        best = None
        if world.ball.known:
            best = (world.ball.sd, to_relative(world.pose, *world.ball.pos))
        if self.use_team_ball and world.team_ball is not None:
            tx, ty, tsd = world.team_ball
            if best is None or tsd < best[0]:
                best = (tsd, to_relative(world.pose, tx, ty))
        return best[1] if best else None

    def _turn_to(self, bearing):
        """Whether LookAtBall turns the body to a ball at this bearing: behind the shoulders,
        or, once turning, until it is well in front."""
        return abs(bearing) > 1.8 or (self.turning_to_look and abs(bearing) > 0.6)

    def _behind(self, world):
        where = self.last_known(world)
        return where is not None and self._turn_to(math.atan2(where[1], where[0]))

    def _at_feet(self, world):
        where = self.last_known(world)
        return where is not None and math.hypot(*where) < AT_FEET_MM

    def _enter(self, state):
        if state != self.state:
            self.turning_to_look = False
            self.state = state
            self.frames_in_state = 0

    # -- the state machine -----------------------------------------------------------------
    def tick(self, world):
        self.frames_in_state += 1
        if not self.ball_lost(world):
            if self.state in ("scan", "look"):
                self._enter("track")
            if self.state == "track" and world.ball.frames_since_seen == 0:
                if self._unconverged_at_ball(world) and self.frames_in_state > UNCONVERGED_EVERY:
                    self._enter("localise")
                elif not self.localised(world) and self.frames_in_state > LOCALISE_EVERY:
                    self._enter("localise")       # a glance up now and then (§7.5.2 Localise)
                elif self.glance_at is not None and self.frames_in_state > GLANCE_EVERY:
                    self._enter("glance")
        elif self.state == "track":
            self._enter("look")
        if self.state == "localise":
            if self._unconverged_at_ball(world):
                done = self.frames_in_state > UNCONVERGED_FRAMES
            else:
                done = self.localised(world) or self.frames_in_state > LOCALISE_MAX_FRAMES
            if done:
                self._enter("look" if self.ball_lost(world) else "track")
        if self.state == "glance" and (self.glance_at is None or self.frames_in_state > GLANCE_FRAMES):
            self._enter("look" if self.ball_lost(world) else "track")
        if self.state == "look" and self.frames_in_state > LOOK_FRAMES and \
                not ((self._at_feet(world) or self._behind(world)) and self.frames_in_state < AT_FEET_FRAMES):
            self._enter("scan")

        body = None
        if self.state in ("look", "scan") and self.expect is not None and world.now_s < self.expect[1]:
            # Lost, with a hint of where it went: look there (and stand) first.
            rx, ry = to_relative(world.pose, *self.expect[0])
            self.camera = choose_camera(self.camera, rx, ry)
            yaw, pitch = aim(rx, ry, self.camera)
            return Command(head=Head(yaw, pitch, 0.8, 0.8), camera=self.camera)
        if self.state == "track":
            head = self._track(world)
        elif self.state == "look":
            head, body = self._look(world)
        elif self.state == "localise":
            head = self._localise(world)
        elif self.state == "glance":
            head = self._glance(world)
        else:
            head, body = self._scan(world)
        cmd = Command(head=head, camera=self.camera)
        if self.move_body and body is not None:
            cmd.body = body
        return cmd

    def _track(self, world):
        rx, ry = world.ball.rr
        self.camera = choose_camera(self.camera, rx, ry)
        yaw, pitch = aim(rx, ry, self.camera)
        return Head(yaw, pitch, 0.6, 0.6)

    def _look(self, world):
        where = self.last_known(world)
        if where is None:
            self._enter("scan")
            return self._scan(world)
        rx, ry = where
        b = math.atan2(ry, rx)
        body = None
        if self._turn_to(b):
            # Behind the shoulders: turn to face it (§7.5.2), until it is well in front: a
            # one-second turn left a ball 0.8 m behind the robot behind it, and the scans from
            # there never found it.
            self.turning_to_look = True
            body = Body("WALK", 0, 0, 0.35 if b > 0 else -0.35)
        elif math.hypot(rx, ry) < AT_FEET_MM:
            # Lost at the feet: the chest, the legs and the feet hide a ball this close from
            # both cameras; step back and away from it until it shows below the lens again (a
            # scan from there never finds it: in the simulator a ball 130 mm beside the right
            # foot stayed lost for 30 s while the robot scanned and turned on the spot).
            body = Body("WALK", -25, -20 if ry > 0 else 20, 0)
            self.camera = "bottom"
            # Look at the last known place first (mostly right: the filter follows odometry),
            # then sweep the near level from that side: a ball lost at the feet has sometimes
            # been pushed on by the walk (seed 13: the filter kept it 130 mm beside the right
            # foot while it lay 330 mm straight ahead, and the head looked right for 10 s).
            yaw = max(-1.0, min(1.0, b)) if self.frames_in_state <= LOOK_FRAMES else self._near_sweep(b)
            return Head(yaw, 0.5, 0.6, 0.6), body
        self.camera = choose_camera(self.camera, rx, ry)
        yaw, pitch = aim(rx, ry, self.camera)
        return Head(yaw, pitch, 0.5, 0.5), body

    def _near_sweep(self, start):
        """Head yaw sweeping +-NEAR_SWEEP_YAW at the feet, from the side of `start` over to the
        other and back, NEAR_SWEEP_FRAMES a sweep."""
        side = 1.0 if start >= 0 else -1.0
        frames = max(0, self.frames_in_state - LOOK_FRAMES)
        phase = (frames % (2 * NEAR_SWEEP_FRAMES)) / NEAR_SWEEP_FRAMES                  # 0..2
        u = 1.0 - phase if phase < 1.0 else phase - 1.0                               # 1..0..1
        return side * NEAR_SWEEP_YAW * (2.0 * u - 1.0)

    def _unconverged_at_ball(self, world):
        return world.pose_sd[0] >= UNCONVERGED_SD and world.ball.known and \
            math.hypot(*world.ball.rr) < UNCONVERGED_NEAR_MM

    def _glance(self, world):
        rx, ry = to_relative(world.pose, *self.glance_at)
        self.camera = "top"
        yaw = max(-1.2, min(1.2, math.atan2(ry, rx)))
        return Head(yaw, GLANCE_PITCH, 0.6, 0.6)

    def _localise(self, world):
        if self._unconverged_at_ball(world):
            # Where the goal "should be" means nothing unconverged: sweep level at once.
            self.camera = "top"
            phase = (self.frames_in_state * FRAME_S * 1.2) % 4.0   # left-right, 3.3 s a period
            yaw = 2.0 * (phase - 1 if phase < 2 else 3 - phase)
            return Head(yaw, GLANCE_PITCH, 0.5, 0.5)
        # Look towards where the opponent goal should be, then sweep high (full_scan: at once).
        gx = world.field.GOAL_POST_X if world.field else 2975
        pitch, limit, cam = LEVELS[3]
        self.camera = cam
        if not self.full_scan and self.frames_in_state < LOCALISE_FRAMES:
            yaw = normalise(math.atan2(-world.pose[1], gx - world.pose[0]) - world.pose[2])
            return Head(max(-limit, min(limit, yaw)), pitch, 0.4, 0.4)
        phase = (self.frames_in_state * FRAME_S * 0.8) % 4.0   # left-right sweep, 5 s a period
        yaw = limit * (phase - 1 if phase < 2 else 3 - phase)
        return Head(yaw, pitch, 0.4, 0.4)

    def _scan(self, world):
        levels = 4 if (not self.localised(world)) else 3
        pitch, limit, cam = LEVELS[self.level % levels]
        self.camera = cam
        target = self.direction * limit
        head = Head(target, pitch, 0.6 if self.fast_scan else SCAN_YAW_SPEED, 0.5)
        body = None
        # At a yaw limit the scan goes straight up/down to the next level (the shortest way).
        if abs(world.head[0] - target) < 0.15:
            self.direction = -self.direction
            self.level += 1
            if self.level % levels == 0:
                self.scans_done += 1
                # A whole scan without the ball: turn the body half a turn, timed (§7.5.2).
                # Towards where the ball was last known; without one, on round the same way
                # (choosing by the head's side turned the robot back and forth over the same
                # half of the field, never facing a ball behind it).
                where = self.last_known(world)
                if where is not None:
                    self.turn_sign = 1 if math.atan2(where[1], where[0]) >= 0 else -1
                self.turn_until = world.now_s + (math.pi / 2 if self.fast_scan else math.pi * 0.6) / TURN_RATE
        if world.now_s < self.turn_until:
            body = Body("FAST", 0, 0, 0.35 * self.turn_sign)
        elif self.fast_scan:
            body = Body("FAST", 0, 0, 0.35 * self.turn_sign)
        else:
            body = Body("STAND")
        return head, body
