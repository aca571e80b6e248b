"""The one module runswift imports (robot/perception/behaviour/PythonBehaviour.cpp): turns the
C++ snapshot into the skills' world (world.py) and their Command into the bound robot.Request.

Only here does Python touch the `robot` module (bound from the C++ definitions, §3.3.1's
"Robot" module), so every skill and role runs on a fake world in the tests without runswift.
A name the C++ enums do not have (a mistyped action or camera) raises here, naming it.
"""
import math

import robot

import registry
from world import Ball, Game, Mate, WorldState

_HEAD_YAW = robot.JOINT_NAMES.index("HeadYaw")
_HEAD_PITCH = robot.JOINT_NAMES.index("HeadPitch")
_UNKNOWN_SD = 1e4
OBSTACLE_MAX_LOST = 30       # cycles: older tracks are not avoided


def world_from(snap):
    loc = snap.localisation
    p = loc.pose
    var = p.var
    if loc.converged:
        sd = (math.sqrt(max(var[0], 0.0)), math.sqrt(max(var[4], 0.0)), math.sqrt(max(var[8], 0.0)))
    else:
        sd = (_UNKNOWN_SD, _UNKNOWN_SD, math.pi)
    rr = loc.ballRr
    ego = loc.ballEgo
    ball = Ball(visible=bool(snap.newFrame and snap.vision.ballSeen),
                frames_since_seen=rr.framesSinceSeen if rr.valid else 10 ** 6,
                rr=(rr.x, rr.y), known=ego.valid, pos=(ego.x, ego.y),
                sd=math.sqrt(max(ego.var[0], ego.var[3], 0.0)) if ego.valid else _UNKNOWN_SD)
    team = loc.ballTeam
    team_ball = None
    if team.valid:
        team_ball = (team.x, team.y, math.sqrt(max(team.var[0], team.var[3], 0.0)))
    g = snap.game
    game = Game(state=g.state.name, phase=g.phase.name, kickoff_ours=g.kickoff.name == "US",
                penalised=g.penalised,
                waiting=bool(g.manualRequestPending and g.manualRequestPenalise),
                goalkeeper=g.goalkeeper or 1, secs_remaining=g.secsRemaining, source=g.source.name)
    mates = []
    for m in snap.mates:
        mv = m.pose.var
        mates.append(Mate(player=m.player, pose=(m.pose.x, m.pose.y, m.pose.theta),
                          pose_sd=math.sqrt(max(mv[0], mv[4], 0.0)), ball_distance=m.ballDistance,
                          ball_heading=m.ballHeading, ball_age_s=m.ballAgeS if m.ballKnown else -1.0,
                          ball_pos=(m.ballX, m.ballY), penalised=m.penalised, fallen=m.fallen,
                          action=m.action.name))
    sonar = snap.sensors.sonar
    joints = snap.sensors.jointAngles
    return WorldState(
        now_s=snap.nowUs / 1e6, player=snap.playerNumber, team=snap.teamNumber,
        pose=(p.x, p.y, p.theta), pose_sd=sd, ball=ball, team_ball=team_ball,
        obstacles=[(o.x, o.y) for o in loc.obstacles if o.lostCount < OBSTACLE_MAX_LOST],
        sonar=(sonar[0], sonar[robot.SONAR_ECHOES]), head=(joints[_HEAD_YAW], joints[_HEAD_PITCH]),
        camera=snap.vision.camera.name, game=game, mates=mates, action=snap.activeAction.name,
        field=robot.field)


def _member(enum, name, what):
    try:
        return enum.__members__[name]
    except KeyError:
        raise ValueError("%s '%s' is not one of the C++ %s: %s"
                         % (what, name, enum.__name__, ", ".join(enum.__members__))) from None


def _rgb(t):
    return robot.Rgb(bool(t[0]), bool(t[1]), bool(t[2]))


def request_from(cmd):
    req = robot.Request()
    a = req.command
    body = robot.Body()
    body.actionType = _member(robot.ActionType, cmd.body.action, "body action")
    body.forward = int(round(cmd.body.forward))
    body.left = int(round(cmd.body.left))
    body.turn = float(cmd.body.turn)
    body.power = float(cmd.body.power)
    a.body = body
    head = robot.Head()
    head.yaw, head.pitch = float(cmd.head.yaw), float(cmd.head.pitch)
    head.yawSpeed, head.pitchSpeed = float(cmd.head.yaw_speed), float(cmd.head.pitch_speed)
    head.isRelative = bool(cmd.head.relative)
    a.head = head
    leds = robot.LED()
    leds.leftEye, leds.rightEye, leds.chestButton = _rgb(cmd.leds.left_eye), _rgb(cmd.leds.right_eye), _rgb(cmd.leds.chest)
    leds.leftEar, leds.rightEar = int(cmd.leds.left_ear), int(cmd.leds.right_ear)
    a.leds = leds
    req.command = a
    req.camera = _member(robot.Camera, cmd.camera, "camera")
    return req


def describe(obj, depth=0):
    """A skill's state for the trace: its `trace()` if it has one, else its state-like
    attributes (state, phase, play, level) and those of the skills it holds, one level down."""
    if hasattr(obj, "trace"):
        return obj.trace()
    parts = []
    for name in ("state", "phase", "play", "role"):
        v = getattr(obj, name, None)
        if isinstance(v, (str, int, float)):
            parts.append("%s=%s" % (name, v))
    if depth == 0:
        for name, v in sorted(vars(obj).items()):
            if hasattr(v, "tick") and not isinstance(v, type):
                inner = describe(v, depth + 1)
                if inner:
                    parts.append("%s[%s]" % (name, inner))
    return " ".join(parts)


class Trace:
    """behaviour.trace: one line per tick, what the skill saw and chose; closed at max_bytes."""

    def __init__(self, path, max_bytes):
        self.file = open(path, "a", buffering=1) if path else None
        # Appended to across reloads (each reload imports this module afresh): the cap counts
        # what the file holds already.
        self.left = max_bytes - (self.file.tell() if self.file else 0)

    def write(self, world, skill, cmd):
        if self.file is None:
            return
        b, h = cmd.body, cmd.head
        line = ("%.2f pose %.0f %.0f %.0f sd %.0f ball %s %.0f %.0f seen-%d game %s %s | %s | %s %.0f %.0f %.2f "
                "head %.2f %.2f %s\n" % (
                    world.now_s, world.pose[0], world.pose[1], math.degrees(world.pose[2]),
                    max(world.pose_sd[0], world.pose_sd[1]), "v" if world.ball.visible else "-",
                    world.ball.rr[0], world.ball.rr[1], min(world.ball.frames_since_seen, 9999),
                    world.game.state, world.action, describe(skill), b.action, b.forward, b.left, b.turn,
                    h.yaw, h.pitch, cmd.camera))
        self.left -= len(line)
        if self.left < 0:
            self.file.write("trace: behaviour.tracemaxkb reached, trace ends here\n")
            self.file.close()
            self.file = None
            return
        self.file.write(line)


class Bridge:
    def __init__(self, skill, trace=None):
        self.skill = skill
        self.trace = trace or Trace("", 0)

    def tick(self, snap):
        world = world_from(snap)
        cmd = self.skill.tick(world)
        self.trace.write(world, self.skill, cmd)
        return request_from(cmd)


def make(skill_name, player, team, trace="", trace_max_bytes=0):
    """Called by runswift after each (re)load: the top-level skill named by behaviour.skill;
    `trace` is behaviour.trace (empty: none)."""
    return Bridge(registry.create(skill_name), Trace(trace, trace_max_bytes) if trace else None)
