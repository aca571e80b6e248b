import math

from fake_world import FakeWorld
from skills.ball import BALL_LOST_FRAMES, LEVELS, BallSkill
from skills.head import choose_camera


def test_ball_lost_after_20_frames_then_look_then_scan():
    w = FakeWorld(ball=(1000.0, 0.0))
    s = BallSkill()
    r = w.add(2, (0.0, 0.0, 0.0), None)
    world = w.world_for(r)
    s.tick(world)
    assert s.state == "track"
    w.ball = [800.0, 1400.0]         # to the left, out of the head's view (not behind)
    for i in range(BALL_LOST_FRAMES):
        world = w.world_for(r)
        s.tick(world)
    assert s.state == "track"
    world = w.world_for(r)
    s.tick(world)
    assert s.state == "look"
    for _ in range(40):
        s.tick(w.world_for(r))
    assert s.state == "scan"


def test_scan_visits_the_pitch_levels_and_finds_the_ball():
    w = FakeWorld(ball=(-300.0, 2500.0))     # far to the left and behind: needs the body turn
    s = BallSkill()

    class Skill:
        def tick(self, world):
            return s.tick(world)

    w.add(2, (0.0, 0.0, 0.0), Skill())
    pitches = set()
    for _ in range(30 * 30):
        w.step()
        pitches.add(round(w.robots[0].last.head.pitch, 2))
        if s.state == "track":
            break
    assert s.state == "track"
    assert len(pitches & {round(p, 2) for p, _, _ in LEVELS}) >= 2


def test_camera_switches_with_distance_and_hysteresis():
    assert choose_camera("top", 500, 0) == "bottom"
    assert choose_camera("bottom", 1000, 0) == "bottom"   # in the band: no flip
    assert choose_camera("bottom", 1500, 0) == "top"
    assert choose_camera("top", 1000, 0) == "top"


def test_a_ball_lost_behind_is_turned_to_before_any_scan():
    """LookAtBall turns the body towards a ball last known behind until it is in front; a
    one-second turn and then a scan from there never found a ball 0.8 m behind the robot."""
    w = FakeWorld(ball=(1000.0, 0.0))
    s = BallSkill()
    r = w.add(2, (0.0, 0.0, 0.0), None)
    s.tick(w.world_for(r))
    w.ball = [-800.0, 100.0]
    turns = 0
    for _ in range(BALL_LOST_FRAMES + 80):
        world = w.world_for(r)
        world.ball.rr = (-800.0, 100.0)      # the filtered ball, behind (the robot does not move)
        cmd = s.tick(world)
        turns += cmd.body is not None and cmd.body.turn > 0
    assert s.state == "look"
    assert turns > 60


def test_the_scan_levels_leave_no_blind_ring_on_the_ground():
    """Every ground distance from the feet to 3 m is inside some scan level's image (the
    camera's vertical field of view about the head pitch plus the camera's tilt)."""
    import math
    from skills.ball import LEVELS
    from skills.head import BOTTOM_TILT, CAMERA_HEIGHT_MM, VFOV_HALF
    bands = []
    for pitch, _limit, cam in LEVELS[:3]:
        axis = pitch + (BOTTOM_TILT if cam == "bottom" else 0.0)   # below the horizon
        bands.append((axis - VFOV_HALF, axis + VFOV_HALF))
    for d in range(150, 3001, 25):
        down = math.atan2(CAMERA_HEIGHT_MM, d)
        assert any(lo <= down <= hi for lo, hi in bands), "a ball %d mm away is in no scan level" % d


def test_a_lost_ball_with_a_hint_is_looked_for_there_first():
    """After a kick the filtered ball stays at the feet; the striker's hint (the kick's
    direction) is where the head looks until it runs out, then LookAtBall and the scan."""
    from fake_world import FakeWorld
    from skills.ball import BallSkill
    w = FakeWorld(ball=(150.0, -60.0))
    s = BallSkill()
    r = w.add(2, (0.0, 0.0, 0.0), None)
    s.tick(w.world_for(r))
    world = w.world_for(r)
    s.expect_at(world, (0.0, 1600.0), 2.0)          # a left side kick
    for _ in range(30):
        world = w.world_for(r)
        world.ball.frames_since_seen = 40            # lost
        world.ball.rr = (150.0, -60.0)               # the filter: where it was
        world.ball.pos = (150.0, -60.0)
        cmd = s.tick(world)
    assert s.state in ("look", "scan")
    assert cmd.head.yaw > 1.2, cmd.head              # to the left, not at the feet (right)
    w.t = 3.0                                        # the hint has run out
    world = w.world_for(r)
    world.ball.frames_since_seen = 40
    world.ball.rr = (150.0, -60.0)
    world.ball.pos = (150.0, -60.0)
    cmd = s.tick(world)
    assert cmd.head.yaw < 1.2, cmd.head
