"""The skills behaviour.skill may name (the top-level skill, §7.3), by name."""
from roles.game_controller import GameController
from roles.goalie import Goalie, PenaltyKeeper
from roles.penalty import PenaltyShooter
from roles.stand import Stand
from roles.striker import Striker
from roles.supporter import Supporter
from roles.tour import Tour

SKILLS = {
    "GameController": GameController,
    "Striker": Striker,
    "Supporter": Supporter,
    "Goalie": Goalie,
    "PenaltyShooter": PenaltyShooter,
    "PenaltyKeeper": PenaltyKeeper,
    "Stand": Stand,
    "Tour": Tour,
}


def create(name):
    if name not in SKILLS:
        raise ValueError("behaviour.skill '%s' is not a skill; known: %s" % (name, ", ".join(sorted(SKILLS))))
    return SKILLS[name]()
