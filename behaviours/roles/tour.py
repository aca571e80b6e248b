"""Tour (behaviour.skill=Tour): issue 13's localisation tour over the whole field. The robot
walks a loop of waypoints through both halves, near all four corners and across the centre
circle, with GotoPoint (§7.5.1), and sweeps its head from side to side at the top camera's
level so that it sees posts, edges and lines in every direction on the way (chapter 5 is
measured on what it sees, not on where it goes). It steers by its own estimate: where the
estimate is wrong the path bends, and loc_eval still compares the estimate with the truth."""
import math

from command import Command, Head
from geometry import to_relative
from skills.goto_point import GotoPoint

# A figure of eight round both halves (mm, field frame; the 2010 field is 6 x 4 m).
WAYPOINTS = [(-2200.0, -1400.0), (-2200.0, 1400.0), (0.0, 0.0), (2200.0, -1400.0),
             (2200.0, 1400.0), (0.0, 0.0)]
REACHED_MM = 350
SCAN_YAW = 1.6            # rad either side
SCAN_PERIOD_S = 6.0       # one sweep left and right
SCAN_PITCH = 0.15         # rad down: the top camera sees from about 1 m to the far goal


class Tour:
    def __init__(self):
        self.goto = GotoPoint()
        self.next = 0
        self.laps = 0

    def tick(self, world):
        x, y = WAYPOINTS[self.next]
        if math.hypot(*to_relative(world.pose, x, y)) < REACHED_MM:
            self.next = (self.next + 1) % len(WAYPOINTS)
            self.laps += self.next == 0
            x, y = WAYPOINTS[self.next]
        body = self.goto.tick(world, (x, y, None))
        yaw = SCAN_YAW * math.sin(2 * math.pi * world.now_s / SCAN_PERIOD_S)
        return Command(body=body, head=Head(yaw=yaw, pitch=SCAN_PITCH, yaw_speed=0.4), camera="top")
