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


def test_a_role_asked_glance_looks_up_at_the_point_now_and_then_and_comes_back():
    """Dribbling (striker DRIBBLE_GLANCE) the head leaves the ball for a level look at the goal
    every GLANCE_EVERY frames, however small the pose's sd, and goes back to the ball."""
    from skills.ball import GLANCE_EVERY, GLANCE_FRAMES, GLANCE_PITCH
    w = FakeWorld(ball=(600.0, 0.0))
    s = BallSkill()
    r = w.add(2, (0.0, 0.0, 0.0), None)
    s.glance_at = (3000.0, 0.0)
    states = []
    for _ in range(3 * (GLANCE_EVERY + GLANCE_FRAMES)):
        cmd = s.tick(w.world_for(r))
        w.apply(r, cmd)
        states.append(s.state)
        if s.state == "glance":
            assert cmd.camera == "top" and abs(cmd.head.pitch - GLANCE_PITCH) < 1e-9
    starts = sum(1 for a, b in zip(states, states[1:]) if a != "glance" and b == "glance")
    assert starts >= 2, starts
    assert states.count("glance") <= starts * (GLANCE_FRAMES + 2)
    s.glance_at = None                      # the role no longer asks: no more glances
    for _ in range(3 * GLANCE_EVERY):
        w.apply(r, s.tick(w.world_for(r)))
        assert s.state != "glance"


def test_unconverged_at_the_ball_sweeps_at_once_and_long():
    """Localisation not converged (the bridge's sd 1e4) with the ball at the feet, where the
    striker holds its kick: the level sweep starts within a second and lasts seconds, not
    the 1.5 s glance every 5 s of an un-localised robot elsewhere."""
    import dataclasses
    from skills.ball import UNCONVERGED_EVERY, UNCONVERGED_FRAMES
    w = FakeWorld(ball=(300.0, 0.0))
    s = BallSkill()
    r = w.add(2, (0.0, 0.0, 0.0), None)
    states, yaws = [], []
    for _ in range(UNCONVERGED_EVERY + UNCONVERGED_FRAMES + 30):
        world = dataclasses.replace(w.world_for(r), pose_sd=(1e4, 1e4, 3.0))
        cmd = s.tick(world)
        w.apply(r, cmd)
        states.append(s.state)
        if s.state == "localise":
            yaws.append(cmd.head.yaw)
    first = states.index("localise")
    assert first <= UNCONVERGED_EVERY + 2, first
    assert states.count("localise") >= UNCONVERGED_FRAMES - 5
    assert max(yaws) > 1.5 and min(yaws) < -1.5          # the sweep goes round both sides
    # Far from the ball the old rhythm holds: no sweep within the first second.
    w2 = FakeWorld(ball=(2500.0, 0.0))
    s2 = BallSkill()
    r2 = w2.add(2, (0.0, 0.0, 0.0), None)
    for _ in range(40):
        world = dataclasses.replace(w2.world_for(r2), pose_sd=(1e4, 1e4, 3.0))
        w2.apply(r2, s2.tick(world))
        assert s2.state != "localise"
