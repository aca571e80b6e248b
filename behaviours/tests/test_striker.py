import math
import random

from fake_world import FIELD, FakeWorld
from roles.striker import Striker


def first_kick(w):
    return bool(w.kicks)


def test_striker_lines_up_behind_the_ball_towards_the_goal():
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


def test_playbook_defensive_in_our_half():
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
