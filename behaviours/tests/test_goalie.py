import math

from fake_world import FIELD, FakeWorld
from roles.goalie import Goalie


def between(goalie_xy, ball, goal=(-FIELD.GOAL_LINE_X, 0.0)):
    """Distance of the goalie from the line ball -> goal centre (mm), and whether it is
    between the two along that line."""
    gx, gy = goal
    bx, by = ball
    dx, dy = bx - gx, by - gy
    length = math.hypot(dx, dy)
    px, py = goalie_xy[0] - gx, goalie_xy[1] - gy
    off = abs(dx * py - dy * px) / length
    along = (dx * px + dy * py) / length
    return off, 0 < along < length


def test_patrol_point_is_on_the_ball_goal_line():
    g = Goalie()
    w = FakeWorld()
    world = w.world_for(w.add(1, (-2500.0, 0.0, 0.0), None))
    for ball in [(0.0, 0.0), (500.0, 1500.0), (-500.0, -1800.0), (2000.0, -300.0)]:
        p = g.patrol_point(world, ball)
        off, inside = between(p, ball)
        assert off < 1.0 and inside, (ball, p)
        assert abs(p[0] - (-FIELD.GOAL_BOX_X)) < 1e-6


def test_goalie_stays_between_ball_and_goal():
    for ball in [(500.0, 1200.0), (0.0, -1500.0), (1500.0, 0.0), (-300.0, 900.0)]:
        w = FakeWorld(ball=ball)
        g = Goalie()
        w.add(1, (-FIELD.GOAL_LINE_X + 200, 0.0, 0.0), g)
        w.run(25)
        r = w.robots[0]
        off, inside = between(r.pose, ball)
        assert g.state == "patrol", ball
        assert off < 150 and inside, (ball, r.pose)
        assert abs(r.pose[2]) < math.radians(15), "the goalie faces up-field"


def test_goalie_intercepts_a_ball_in_front_of_goal_and_clears_it():
    w = FakeWorld(ball=(-1500.0, 300.0))
    g = Goalie()
    w.add(1, (-FIELD.GOAL_BOX_X, 0.0, 0.0), g)
    w.run(30, until=lambda fw: bool(fw.kicks))
    assert g.state == "intercept" or w.kicks
    assert w.kicks, "the goalie cleared the ball"
    direction = w.kicks[0][4]
    assert abs(math.remainder(direction, 2 * math.pi)) < math.radians(95), "cleared away from our goal"


def test_the_penalty_keeper_stays_in_its_box_and_clears_a_ball_that_comes_in():
    """A shoot-out: the ball on the penalty mark is the shooter's; the keeper keeps between
    it and the goal on its box line, and clears the ball once it is inside the box."""
    from roles.goalie import PenaltyKeeper
    mark = (-1200.0, 0.0)
    w = FakeWorld(ball=mark)
    g = PenaltyKeeper()
    w.add(1, (-FIELD.GOAL_LINE_X + 300, 0.0, 0.0), g)
    w.run(20)
    r = w.robots[0]
    assert g.state == "patrol" and not w.kicks, "went out to the ball on the mark"
    assert r.pose[0] < -FIELD.GOAL_BOX_X + 150, r.pose
    off, inside = between(r.pose, mark)
    assert off < 150 and inside, r.pose
    # The ball in the box (a shot the keeper stopped): it clears it.
    w.ball = [-FIELD.GOAL_BOX_X - 300.0, 200.0]
    w.run(30, until=lambda fw: bool(fw.kicks))
    assert w.kicks, "the keeper did not clear a ball in its box"
