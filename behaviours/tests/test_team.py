import math
import random

from fake_world import FakeWorld
from roles.game_controller import GameController
from roles.team import SWITCH_FRAMES, YIELD_FRAMES, Election, elect


def test_elect_ties_go_to_the_lower_number():
    assert elect({2: 1000, 3: 900}) == 2      # within TIE_MM: equal
    assert elect({2: 1000, 3: 600}) == 3
    assert elect({}) is None
    assert elect({3: 500, 2: 500}) == 2


class _W:
    def __init__(self, costs, player=4):
        self.costs = costs
        self.player = player


def test_the_striker_yields_quickly_and_claims_slowly():
    e = Election()
    e.candidates = lambda world, goal: world.costs
    assert e.tick(_W({2: 500, 3: 1500}, player=2), None) == 2
    for i in range(YIELD_FRAMES - 1):
        assert e.tick(_W({2: 1500, 3: 500}, player=2), None) == 2
    assert e.tick(_W({2: 1500, 3: 500}, player=2), None) == 3
    for i in range(SWITCH_FRAMES - 1):
        assert e.tick(_W({2: 500, 3: 1500}, player=2), None) == 3
    assert e.tick(_W({2: 500, 3: 1500}, player=2), None) == 2


def test_a_new_result_must_hold_before_it_is_adopted():
    e = Election()
    e.candidates = lambda world, goal: world.costs
    assert e.tick(_W({2: 500, 3: 1500}), None) == 2
    for i in range(SWITCH_FRAMES - 1):   # robot 4's view: 3 must beat 2 for a while
        assert e.tick(_W({2: 1500, 3: 500}), None) == 2
    assert e.tick(_W({2: 1500, 3: 500}), None) == 3
    assert e.tick(_W({3: 500}), None) == 3
    assert e.tick(_W({2: 500}), None) == 2     # the striker gone: at once


def strikers(w):
    return [r.player for r in w.robots if r.skill.role in ("striker", "kickoff")]


def test_never_two_strikers_for_long():
    rng = random.Random(11)
    worst_run = 0
    total_two = 0
    cycles = 0
    for trial in range(5):
        ball = (rng.uniform(-1500, 1500), rng.uniform(-1500, 1500))
        w = FakeWorld(ball=ball, seed=trial, noise_mm=40.0, kickoff_ours=False)
        for p in (2, 3, 4):
            # Similar distances to the ball: the hard case for the election.
            a = rng.uniform(-math.pi, math.pi)
            w.add(p, (ball[0] + 1200 * math.cos(a), ball[1] + 1200 * math.sin(a), rng.uniform(-3, 3)),
                  GameController())
        run = 0
        for _ in range(int(40 / (1 / 30.0))):
            w.step()
            cycles += 1
            n = len(strikers(w))
            if n > 1:
                run += 1
                total_two += 1
                worst_run = max(worst_run, run)
            else:
                run = 0
    # A disagreement lasts at most two packet intervals (5 Hz: 6 cycles each; the better
    # robot's packet must arrive) plus the wait before a robot claims the role.
    print("two strikers: worst %d cycles, %d of %d cycles" % (worst_run, total_two, cycles))
    assert worst_run <= 2 * 6 + SWITCH_FRAMES, worst_run
    assert total_two < 0.05 * cycles, (total_two, cycles)


def test_there_is_always_a_striker_when_the_ball_is_known():
    w = FakeWorld(ball=(0.0, 0.0))
    for p, x in ((2, -1000.0), (3, -1500.0)):
        w.add(p, (x, 0.0, 0.0), GameController())
    w.run(3)
    assert strikers(w) == [2]
