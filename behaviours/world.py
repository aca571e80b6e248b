"""The world as skills see it: a small interface, filled each cycle from runswift's snapshot by
bridge.RobotWorld, or by a fake world in the tests. Skills read only these attributes.

  now_s            seconds (Motion's clock)
  player, team     our player and team numbers
  pose             (x mm, y mm, theta rad) field pose (chapter 5)
  pose_sd          (sx mm, sy mm, stheta rad) its standard deviations
  ball             a Ball (below)
  team_ball        (x, y, sd mm) or None: the team's ball (§5.6.3)
  obstacles        [(x, y)] robot-relative mm, tracked robots (§5.7)
  sonar            (left m, right m): nearest echo each side (§6.15)
  head             (yaw, pitch) rad, measured
  camera           the camera of the newest frame ("top", "bottom")
  game             a Game (below)
  mates            [Mate]: team-mates heard recently (§7.6.1)
  action           the body action Motion runs (a C++ ActionType name)
  field            the field constants (C++ FieldGeometry.hpp names: GOAL_LINE_X, ...)
"""
from dataclasses import dataclass, field as dfield


@dataclass
class Ball:
    visible: bool = False        # seen in this cycle's frame
    frames_since_seen: int = 10 ** 6
    rr: tuple = (0.0, 0.0)       # robot-relative (x, y) mm, filtered (§5.6.1)
    known: bool = False          # the ego ball is valid
    pos: tuple = (0.0, 0.0)      # field (x, y) mm (§5.6.2)
    sd: float = 1e4              # mm


@dataclass
class Game:
    state: str = "INITIAL"       # a C++ gc::GameState name
    phase: str = "NORMAL"        # gc::GamePhase
    kickoff_ours: bool = False
    penalised: bool = False
    waiting: bool = False        # a chest-button request not yet confirmed (stand still)
    goalkeeper: int = 1          # our goalkeeper's player number
    secs_remaining: int = 600
    source: str = "Fallback"


@dataclass
class Mate:
    player: int = 0
    pose: tuple = (0.0, 0.0, 0.0)
    pose_sd: float = 1e4
    ball_distance: float = 1e5   # mm, its own distance to the ball
    ball_heading: float = 0.0
    ball_age_s: float = -1.0     # -1: never seen
    ball_pos: tuple = (0.0, 0.0)
    penalised: bool = False
    fallen: bool = False
    action: str = "NONE"


@dataclass
class WorldState:
    now_s: float = 0.0
    player: int = 2
    team: int = 19
    pose: tuple = (0.0, 0.0, 0.0)
    pose_sd: tuple = (1e4, 1e4, 3.0)
    ball: Ball = dfield(default_factory=Ball)
    team_ball: object = None
    obstacles: list = dfield(default_factory=list)
    sonar: tuple = (2.54, 2.54)
    head: tuple = (0.0, 0.0)
    camera: str = "top"
    game: Game = dfield(default_factory=Game)
    mates: list = dfield(default_factory=list)
    action: str = "NONE"
    field: object = None
