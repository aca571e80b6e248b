import math
import random

from fake_world import FIELD, FakeWorld
from roles import striker
from roles.striker import Striker


def first_kick(w):
    return bool(w.kicks)


def test_striker_lines_up_behind_the_ball_towards_the_goal(monkeypatch):
    # The line-up and kick alone (Dribble Forward would walk some of these balls in).
    monkeypatch.setattr(striker, "DRIBBLE_FIELD", False)
    rng = random.Random(7)
    goal = (FIELD.GOAL_LINE_X, 0.0)
    for trial in range(12):
        ball = (rng.uniform(300, 1800), rng.uniform(-1500, 1500))
        start = (rng.uniform(-2500, 0), rng.uniform(-1800, 1800), rng.uniform(-math.pi, math.pi))
        w = FakeWorld(ball=ball, seed=trial)
        s = Striker()
        w.add(2, start, s)
        assert w.run(90, until=first_kick), "trial %d: no kick (ball %s, start %s)" % (trial, ball, start)
        t, player, pose, bpos, direction = w.kicks[0]
        to_goal = math.atan2(goal[1] - bpos[1], goal[0] - bpos[0])
        # The kick goes towards the goal ...
        assert abs(math.remainder(direction - to_goal, 2 * math.pi)) < math.radians(15), trial
        # ... from a robot standing at the ball (the kick spot) on the far side from the goal.
        rr = (bpos[0] - pose[0], bpos[1] - pose[1])
        assert math.hypot(*rr) < 250, trial
        away = math.atan2(pose[1] - bpos[1], pose[0] - bpos[0])
        assert abs(math.remainder(away - to_goal, 2 * math.pi)) > math.radians(60), trial


def test_striker_scores_into_an_empty_goal_in_the_fake_world():
    rng = random.Random(3)
    scored = 0
    for trial in range(6):
        ball = (rng.uniform(-500, 1500), rng.uniform(-1200, 1200))
        w = FakeWorld(ball=ball, seed=trial)
        w.add(2, (0.0, 0.0, 0.0), Striker())
        scored += w.run(120, until=FakeWorld.goal_scored)
    assert scored >= 5, scored


def test_playbook_dribbles_close_to_the_goal():
    w = FakeWorld(ball=(FIELD.GOAL_LINE_X - 400, 100.0))
    s = Striker()
    w.add(2, (FIELD.GOAL_LINE_X - 700, 100.0, 0.0), s)
    w.run(1)
    assert s.play == "dribble_goal"
    # ... but not from 2 m away: dribble() walks round behind the ball at full speed; the
    # line-up and a kick get there (seed 19 went in circles between the two plays).
    w = FakeWorld(ball=(FIELD.GOAL_LINE_X - 400, 100.0))
    s = Striker()
    w.add(2, (FIELD.GOAL_LINE_X - 2400, 100.0, 0.0), s)
    w.run(1)
    assert s.play == "default"


def test_the_dribble_at_the_goal_goes_on_while_the_robot_turns_behind_the_ball():
    """dribble() turns the robot round behind the ball: the play stays a dribble while the
    ball is near the goal, whichever way the robot faces meanwhile."""
    s = Striker()
    goal = (FIELD.GOAL_LINE_X, 0.0)
    ball = (goal[0] - 150.0, 450.0)
    w = FakeWorld(ball=ball)
    r = w.add(2, (goal[0] - 600.0, 300.0, 0.0), s)
    assert s.choose_play(w.world_for(r), ball) == "dribble_goal"
    s.play = "dribble_goal"
    r.pose = (goal[0] - 400.0, 100.0, math.radians(-90))   # going round, facing the side line
    assert s.choose_play(w.world_for(r), ball) == "dribble_goal"


def test_playbook_defensive_in_our_half(monkeypatch):
    monkeypatch.setattr(striker, "DRIBBLE_FIELD", False)
    w = FakeWorld(ball=(-1500.0, 0.0))
    s = Striker()
    w.add(2, (-2000.0, 0.0, 0.0), s)
    w.run(1)
    assert s.play == "defensive_quick"
    w = FakeWorld(ball=(-1500.0, 0.0))
    s = Striker()
    w.add(2, (-1000.0, 0.0, math.pi), s)
    w.run(0.1)
    assert s.play == "defensive_slow"


def test_behind_the_ball_with_the_way_clear_the_striker_dribbles_it_forward():
    w = FakeWorld(ball=(-1500.0, 200.0))
    s = Striker()
    r = w.add(2, (-2100.0, 0.0, 0.3), s)
    w.run(1)
    assert s.play == "dribble_field"
    w.run(5)
    assert not w.kicks
    assert w.ball[0] > -500.0, w.ball


def test_no_dribble_forward_from_in_front_of_the_ball_or_towards_a_robot():
    w = FakeWorld(ball=(-1500.0, 0.0))
    s = Striker()
    r = w.add(2, (-1000.0, 0.0, math.pi), s)      # in front of the ball, facing it
    w.run(0.1)
    assert s.play != "dribble_field"
    w = FakeWorld(ball=(-1500.0, 0.0))
    s = Striker()
    r = w.add(2, (-2000.0, 0.0, 0.0), s)
    world = w.world_for(r)
    world.obstacles = [(900.0, 50.0)]
    assert s.choose_play(world, (-1500.0, 0.0)) != "dribble_field"


def test_defensive_quick_walks_to_a_ball_beside_it():
    """Careless (our half, facing the goal) the striker still walks to a far ball; in the
    simulator it side-stepped at 30 mm a step towards a ball 2 m to its left."""
    w = FakeWorld(ball=(-300.0, 1900.0))
    s = Striker()
    r = w.add(2, (-300.0, 0.0, 0.0), s)
    w.run(20, until=first_kick)
    assert s.play in ("defensive_quick", "defensive_slow", "default", "approach_behind", "dribble_field")
    assert w.kicks or math.hypot(r.pose[0] + 300.0, r.pose[1] - 1900.0) < 400, r.pose


def test_a_ball_lost_at_the_feet_makes_the_robot_step_back():
    from skills.ball import BallSkill
    w = FakeWorld(ball=(400.0, 0.0))
    s = BallSkill()
    r = w.add(2, (0.0, 0.0, 0.0), None)
    s.tick(w.world_for(r))
    w.ball = [80.0, 10.0]            # under the chest: hidden
    world = None
    for _ in range(30):
        world = w.world_for(r)
        # the filtered ball still knows where it went
        world.ball.rr = (80.0, 10.0)
        cmd = s.tick(world)
    assert s.state == "look"
    assert cmd.body is not None and cmd.body.action == "WALK" and cmd.body.forward < 0
    # ... and goes on stepping back rather than scanning from where it cannot be seen.
    for _ in range(60):
        world = w.world_for(r)
        world.ball.rr = (80.0, 10.0)
        cmd = s.tick(world)
    assert s.state == "look" and cmd.body.forward < 0


def test_a_ball_lost_at_the_feet_is_looked_for_on_both_sides():
    """The filter's last place of a ball lost at the feet is often stale (the walk pushed the
    ball on): the head sweeps the near field on both sides, not only towards that place."""
    from skills.ball import BallSkill, LOOK_FRAMES, NEAR_SWEEP_FRAMES
    w = FakeWorld(ball=(400.0, 0.0))
    s = BallSkill()
    r = w.add(2, (0.0, 0.0, 0.0), None)
    s.tick(w.world_for(r))
    w.ball = [2500.0, 2500.0]        # gone from view
    yaws = []
    for _ in range(25 + LOOK_FRAMES + 2 * NEAR_SWEEP_FRAMES):
        world = w.world_for(r)
        world.ball.rr = world.ball.pos = (40.0, -130.0)   # the filter: beside the right foot
        cmd = s.tick(world)
        if s.state == "look":
            yaws.append(cmd.head.yaw)
    assert yaws and min(yaws) < -0.8 and max(yaws) > 0.8, "the head never swept both sides: %s" % yaws


def test_far_off_the_heading_the_robot_circles_the_ball_instead_of_walking_at_it():
    """Closing in while turning pushes the ball along the robot's heading: 90 degrees off the
    kick's heading, the robot does not step towards a ball 220 mm ahead."""
    from skills.approach_kick import ApproachKick
    w = FakeWorld(ball=(220.0, 60.0))
    k = ApproachKick()
    r = w.add(2, (0.0, 0.0, math.pi / 2), None)     # facing the side line, goal at +x
    world = w.world_for(r)
    world.ball.rr = (220.0, 60.0)
    body = k.tick(world, (FIELD.GOAL_LINE_X, 0.0), kick_mask=("forward",))
    assert body.action == "WALK" and body.forward <= 1.0 and abs(body.turn) > 0.05, body


def test_the_kick_phase_ends_while_motion_still_reports_kick():
    """KickGenerator holds its end pose while KICK is asked for, so Motion reports KICK as long
    as the skill asks: the skill must let go by itself (it froze for 40 s in the simulator)."""
    from skills.approach_kick import KICK_FRAMES, ApproachKick
    w = FakeWorld(ball=(150.0, 60.0))
    k = ApproachKick()
    r = w.add(2, (0.0, 0.0, 0.0), None)
    k.phase, k.kind, k.kicking_frames = "kick", "forward", 0
    for _ in range(KICK_FRAMES + 2):
        world = w.world_for(r)
        world.action = "KICK"
        k.tick(world, (FIELD.GOAL_LINE_X, 0.0))
    assert k.kicks == 1   # let go once (and, the ball still on the spot, asked for the next kick)


def test_the_robot_stands_before_it_kicks():
    """A KICK asked for mid-stride starts after the walk's last steps, which carry the feet past
    the spot: on the spot while walking, the skill stands first and kicks once Motion stands."""
    from skills.approach_kick import ApproachKick
    w = FakeWorld(ball=(130.0, 60.0))
    k = ApproachKick()
    r = w.add(2, (0.0, 0.0, 0.0), None)
    world = w.world_for(r)
    world.action = "WALK"
    goal = (FIELD.GOAL_LINE_X, 0.0)
    assert k.tick(world, goal).action == "STAND" and k.phase == "settle"
    assert k.tick(world, goal).action == "STAND"        # Motion still walking
    world.action = "STAND"
    # Motion stands, but the body may still be coasting: the skill waits for the ball to keep
    # still relative to the robot before it looks again and kicks.
    from skills.approach_kick import SETTLE_STILL_FRAMES
    drift = 0.0
    for _ in range(SETTLE_STILL_FRAMES):
        drift -= 3.0                                   # the robot coasts on, 3 mm a frame
        world.ball.rr = (130.0 + drift, 60.0)
        assert k.tick(world, goal).action == "STAND", "kicked while the robot still moved"
    world.ball.rr = (130.0, 60.0)
    actions = []
    for _ in range(2 * SETTLE_STILL_FRAMES + 2):
        actions.append(k.tick(world, goal).action)
    assert "KICK" in actions, "never kicked once at rest on the spot: %s" % actions
    assert actions.index("KICK") >= SETTLE_STILL_FRAMES - 1, "kicked before the robot was seen at rest"


def test_a_side_kick_goes_on_the_filtered_ball_the_cameras_cannot_see():
    """The side kick's spot (40, +-130) is beside the foot, out of both cameras' view: a ball
    seen a moment ago and kept there by the filter is kicked, after the robot stands still."""
    from skills.approach_kick import ApproachKick, SETTLE_FRAMES
    w = FakeWorld(ball=(40.0, 130.0))
    k = ApproachKick()
    r = w.add(2, (0.0, 0.0, 0.0), None)
    world = w.world_for(r)
    world.ball.rr = (40.0, 130.0)
    world.ball.frames_since_seen = 20          # hidden by the leg since
    world.ball.visible = False
    actions = [k.tick(world, (0.0, 2000.0), careful=False, kick_mask=("left",)).action
               for _ in range(SETTLE_FRAMES + 3)]
    assert actions[0] == "STAND" and "KICK" in actions, actions
