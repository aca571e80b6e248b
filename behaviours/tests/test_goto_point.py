import math

from fake_world import FakeWorld
from skills.goto_point import CLOSE_MM, FAR_MM, GotoPoint
from command import Command


class GotoSkill:
    def __init__(self, target, force_a=False):
        self.g = GotoPoint(force_a=force_a)
        self.target = target
        self.states = []

    def tick(self, world):
        body = self.g.tick(world, self.target)
        self.states.append(self.g.state)
        return Command(body=body)


def arrived(target):
    def check(w):
        r = w.robots[0]
        return (math.hypot(r.pose[0] - target[0], r.pose[1] - target[1]) < 100
                and abs(math.remainder(r.pose[2] - target[2], 2 * math.pi)) < math.radians(10))
    return check


def test_reaches_a_far_point_with_its_heading():
    target = (1500.0, 800.0, math.pi / 2)
    w = FakeWorld()
    s = GotoSkill(target)
    w.add(2, (-2500.0, -1200.0, math.pi), s)
    assert w.run(60, until=arrived(target)), "did not arrive: %s" % (w.robots[0].pose,)
    # Far away it used state B (FAST, facing the target), close by state A.
    assert s.states[0] == "B" and s.states[-1] == "A"


def test_reaches_points_all_round():
    for i in range(8):
        a = i * math.pi / 4
        target = (300 * math.cos(a) + 200, 1000 * math.sin(a), -a)
        w = FakeWorld()
        w.add(2, (0.0, 0.0, 0.0), GotoSkill(target))
        assert w.run(40, until=arrived(target)), "did not reach %s: %s" % (target, w.robots[0].pose)


def test_hysteresis_keeps_the_state_between_600_and_1500():
    w = FakeWorld()
    g = GotoPoint()
    world = w.world_for(w.add(2, (0.0, 0.0, 0.0), None))
    g.tick(world, (FAR_MM + 100, 0.0, 0.0))
    assert g.state == "B"
    g.tick(world, ((CLOSE_MM + FAR_MM) / 2, 0.0, 0.0))
    assert g.state == "B"          # still far mode in the band
    g.tick(world, (CLOSE_MM - 100, 0.0, 0.0))
    assert g.state == "A"
    g.tick(world, ((CLOSE_MM + FAR_MM) / 2, 0.0, 0.0))
    assert g.state == "A"          # and close mode in the band


def test_force_a_always_faces_the_heading():
    g = GotoPoint(force_a=True)
    w = FakeWorld()
    world = w.world_for(w.add(1, (0.0, 0.0, 0.0), None))
    body = g.tick(world, (3000.0, 0.0, 0.0))
    assert g.state == "A" and body.action == "WALK"
