from command import Body
from fake_world import FakeWorld
from roles.avoidance import BLOCKED_S, ESCAPE_S, Unstick


def _world(w, r, obstacles):
    world = w.world_for(r)
    world.obstacles = obstacles
    return world


def test_a_striker_pushing_into_a_robot_backs_off_sideways_and_then_goes_on():
    w = FakeWorld(ball=(600.0, 0.0))
    r = w.add(2, (0.0, 0.0, 0.0), None)
    u = Unstick()
    forward = Body("WALK", 70.0, 0.0, 0.0)
    # Walking into a robot 250 mm ahead, a little to the left, and not getting anywhere.
    bodies = []
    while w.t < BLOCKED_S + 0.5:
        bodies.append(u.tick(_world(w, r, [(250.0, 40.0)]), forward))
        w.t += 1 / 30.0
    assert bodies[0] is forward                       # at first it pushes on (§7.6.6)
    assert bodies[-1].forward < 0 and bodies[-1].left < 0, bodies[-1]   # back and to the right
    # The escape lasts ESCAPE_S whatever it sees, then the body is the skill's again.
    w.t += ESCAPE_S
    assert u.tick(_world(w, r, []), forward) is forward


def test_no_unstick_while_the_robot_makes_progress_or_sees_nothing_close():
    w = FakeWorld(ball=(600.0, 0.0))
    r = w.add(2, (0.0, 0.0, 0.0), None)
    u = Unstick()
    forward = Body("WALK", 70.0, 0.0, 0.0)
    while w.t < 3 * BLOCKED_S:
        r.pose[0] += 10.0                             # walking on, 300 mm/s, beside a robot
        assert u.tick(_world(w, r, [(300.0, 100.0)]), forward) is forward
        w.t += 1 / 30.0
    u = Unstick()
    while w.t < 6 * BLOCKED_S:                        # standing still, the robot 900 mm off
        assert u.tick(_world(w, r, [(900.0, 0.0)]), forward) is forward
        w.t += 1 / 30.0
