"""Stand: stand where placed, head still, whatever the game state (behaviour.skill=Stand).
The opponents of the "three against three standing robots" match (issue 14): obstacles that
are robots, seen and bumped into as robots are, that never play the ball."""
from command import stand


class Stand:
    def tick(self, world):
        return stand()
