"""The top-level skill ([C] GameControllerSkill, §7.3): what the robot does in each
GameController state (§3.4.1).
 - INITIAL: stand still, head straight.
 - READY: walk to the legal kick-off position of its role (roles/kickoff.py), side-stepping
   what the sonar sees (§7.6.6).
 - SET: stand; the head keeps the ball in view.
 - PLAYING: the goalie plays goalie; the field players elect a striker (§7.6.1), the rest
   support; our kick-off's striker opens with the kick-off strategy (§7.6.5). In a penalty
   shoot-out the kicking team's robot is the penalty shooter (§7.6.7).
 - PENALISED: stand, head still; once unpenalised it re-localises (the referee carried it) for
   RELOCALISE_S before it plays on.
 - FINISHED: stand.
 A chest-button request still waiting for the GameController also stands. Without a
 GameController the chest button starts the game (the GameController thread's fallback game:
 a press penalises, the next unpenalises into PLAYING).
"""
import math

from command import Body, Command, Head, stand
from roles import kickoff
from roles.avoidance import ready_sidestep
from roles.goalie import Goalie
from roles.penalty import PenaltyShooter
from roles.striker import Striker
from roles.supporter import Supporter
from roles.team import Election
from skills.approach_kick import ApproachKick
from skills.ball import BallSkill, L_WELL_DONE
from skills.goto_point import GotoPoint

RELOCALISE_S = 3.0
OPENING_S = 10.0


class GameController:
    def __init__(self):
        self.striker = Striker()
        self.supporter = Supporter()
        self.goalie = Goalie()
        self.penalty = None
        self.election = Election()
        self.ready_goto = GotoPoint()
        self.set_ball = BallSkill(move_body=False)
        self.relocalise = BallSkill(localise=L_WELL_DONE, move_body=False, full_scan=True)
        self.was_penalised = False
        self.relocalise_until = 0.0
        self.playing_since = None
        self.opening = ApproachKick()
        self.role = "none"
        self.last_state = None

    def is_goalie(self, world):
        return world.player == (world.game.goalkeeper or 1)

    def kickoff_striker(self, world):
        """The kick-off's striker: the lowest-numbered field player on the field."""
        goalie = world.game.goalkeeper or 1
        players = [world.player] + [m.player for m in world.mates if not m.penalised]
        field = sorted(p for p in players if p != goalie)
        return field[0] if field else world.player

    def ready_role(self, world):
        if self.is_goalie(world):
            return "goalie"
        if world.player == self.kickoff_striker(world):
            return "striker"
        goalie = world.game.goalkeeper or 1
        others = sorted(p for p in [world.player] + [m.player for m in world.mates] if p != goalie)
        return "supporter" if others.index(world.player) == 1 else "defender"

    def tick(self, world):
        g = world.game
        if g.state != self.last_state:
            if g.state == "PLAYING":
                self.playing_since = world.now_s
            self.last_state = g.state
        if g.penalised:
            self.was_penalised = True
            self.role = "penalised"
            return stand(Head(0.0, 0.0, relative=True))
        if self.was_penalised:
            self.was_penalised = False
            self.relocalise_until = world.now_s + RELOCALISE_S
        if g.waiting:
            return stand(Head(0.0, 0.0, relative=True))
        if g.state == "INITIAL" or g.state == "FINISHED" or g.state == "STANDBY":
            self.role = "none"
            return stand()
        if g.state == "READY":
            role = self.ready_role(world)
            self.role = "ready-" + role
            target = kickoff.ready_position(world, role)
            body = self.ready_goto.tick(world, target)
            body = ready_sidestep(world, body)
            cmd = self.set_ball.tick(world)
            cmd.body = body
            return cmd
        if g.state == "SET":
            self.role = "set"
            cmd = self.set_ball.tick(world)
            cmd.body = Body("STAND")
            return cmd
        # PLAYING.
        if world.now_s < self.relocalise_until:
            self.role = "relocalise"
            cmd = self.relocalise.tick(world)
            cmd.body = Body("STAND")
            return cmd
        if g.phase == "PENALTYSHOOT":
            if g.kickoff_ours:
                self.role = "penalty-shooter"
                self.penalty = self.penalty or PenaltyShooter()
                return self.penalty.tick(world)
            self.role = "goalie"
            return self.goalie.tick(world, shootout=True)
        goal = (world.field.GOAL_LINE_X, 0.0)
        striker = self.election.tick(world, goal)
        if self.is_goalie(world):
            self.role = "goalie"
            return self.goalie.tick(world, striker_is_me=(striker == world.player) if striker else None)
        if (g.kickoff_ours and self.playing_since is not None and world.now_s - self.playing_since < OPENING_S
                and world.player == self.kickoff_striker(world) and self.opening.kicks == 0
                and striker in (None, world.player)
                and not self.striker.ball.ball_lost(world)):
            self.role = "kickoff"
            cmd = self.striker.ball.tick(world)
            cmd.body = self.opening.tick(world, kickoff.opening_target(world), careful=False,
                                         power=kickoff.KICKOFF_POWER, kick_mask=("forward",))
            return cmd
        if striker is None:
            self.role = "search"             # nobody knows where the ball is: everybody looks
            return self.striker.tick(world)
        if striker == world.player:
            self.role = "striker"
            return self.striker.tick(world)
        self.role = "supporter"
        return self.supporter.tick(world)
