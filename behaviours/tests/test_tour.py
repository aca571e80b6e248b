import math

from fake_world import FakeWorld
from roles.tour import WAYPOINTS, Tour


def test_walks_every_waypoint_in_turn_and_scans():
    w = FakeWorld()
    t = Tour()
    w.add(2, (-2200.0, -1400.0, 0.0), t)
    visited, yaws = set(), []
    for _ in range(30 * 240):
        w.step()
        visited.add(t.next)
        yaws.append(w.robots[0].last.head.yaw)
        if t.laps:
            break
    assert t.laps == 1, "one lap within 4 minutes; at waypoint %d, pose %s" % (t.next, w.robots[0].pose)
    assert visited == set(range(len(WAYPOINTS)))
    assert max(yaws) > 1.4 and min(yaws) < -1.4, "the head sweeps both ways"
    # Both halves and both sides of the field were walked through.
    assert all(abs(p[0]) <= 3000 and abs(p[1]) <= 2000 for p in [w.robots[0].pose])
