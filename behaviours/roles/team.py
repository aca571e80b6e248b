"""Team play (report §7.6.1): who is the striker, from the state the robots share (pose and
the ball's robot-relative distance in every team packet; no messages, as in 2010).

The striker is the robot closest to kicking the ball at the goal with a forward kick: its
distance to the ball plus a penalty for the angle it would have to rotate about the ball.

2010 made the switch asymmetric so that two robots at similar distances did not swap roles on
every rock of the walk, and accepted that both then "charge ... until they both get close".
Each robot held its own idea of the striker, so two robots could each hold themselves for as
long as their costs stayed near. Here the election needs no memory that could differ between
robots: among the robots whose cost is within TIE_MM of the best, the lowest player number is
the striker, so two robots at similar distances agree at once instead of both charging; and a
change of the result is adopted only after it has held for SWITCH_FRAMES cycles (the
hysteresis, in time), so noise in the distances does not flip the role. Like 2010's the
hysteresis is asymmetric, but the other way round: taking the role waits SWITCH_FRAMES,
giving it up to a better robot only YIELD_FRAMES, so a disagreement ends as soon as the
striker hears of the better one (two strikers push each other and get penalised; no striker
for a moment costs little). Every robot runs the same rule over the same packets; they
disagree only while their views of the costs straddle a boundary (about one packet interval,
200 ms, plus the wait).

Unlike 2010 the goalie is part of it: it may be elected only for a ball deep in our half
(GOALIE_ZONE_X), so it leaves its goal only for a ball it is best placed for, and the field
players then support instead of getting in its way.
"""
import math

from geometry import bearing, dist, normalise

ROTATION_PENALTY_MM_PER_RAD = 400.0
TIE_MM = 300.0               # costs this close count as equal: the lower player number strikes
SWITCH_FRAMES = 10           # a new result must hold this many cycles (1/3 s) to be adopted ...
YIELD_FRAMES = 2             # ... but giving the role up to another robot takes only this many
BALL_FORGET_S = 4.0          # a robot that has not seen the ball for this long cannot strike
GOALIE_ZONE_X = -800.0       # §7.6.4: the goalie goes for balls behind this line
FALLEN_PENALTY_MM = 1500.0


def strike_cost(pose, ball, goal):
    """§7.6.1 cost: distance to the ball + the rotation about it for a forward kick."""
    d = dist(pose, ball)
    approach = bearing(pose, ball)
    shoot = bearing(ball, goal)
    return d + ROTATION_PENALTY_MM_PER_RAD * abs(normalise(shoot - approach))


def elect(costs):
    """The striker of {player: cost}: the lowest number within TIE_MM of the best cost."""
    if not costs:
        return None
    best = min(costs.values())
    return min(p for p, c in costs.items() if c < best + TIE_MM)


class Election:
    def __init__(self):
        self.striker = None          # the adopted result
        self.pending = None          # a different result and how long it has held
        self.pending_frames = 0

    def candidates(self, world, goal):
        """{player: cost} of every robot that may strike, ourselves included."""
        out = {}
        ball_known = world.ball.frames_since_seen < 30 * BALL_FORGET_S and world.ball.known
        ball = world.ball.pos if ball_known else (world.team_ball[:2] if world.team_ball else None)
        goalie = world.game.goalkeeper or 1
        if ball is not None and not world.game.penalised:
            if world.player != goalie or ball[0] < GOALIE_ZONE_X:
                out[world.player] = strike_cost(world.pose, ball, goal)
        for m in world.mates:
            if m.penalised or m.ball_age_s < 0 or m.ball_age_s > BALL_FORGET_S:
                continue
            if m.player == goalie and m.ball_pos[0] >= GOALIE_ZONE_X:
                continue
            # The mate's own view of the ball (its distance and heading), and its pose.
            mb = (m.pose[0] + m.ball_distance * math.cos(m.pose[2] + m.ball_heading),
                  m.pose[1] + m.ball_distance * math.sin(m.pose[2] + m.ball_heading))
            c = strike_cost(m.pose, mb, goal)
            if m.fallen:
                c += FALLEN_PENALTY_MM
            out[m.player] = c
        return out

    def tick(self, world, goal):
        """The striker's player number (None: nobody knows where the ball is)."""
        me = world.player
        costs = self.candidates(world, goal)
        raw = elect(costs)
        if self.striker not in costs:       # gone, penalised or lost the ball: no waiting
            self.striker, self.pending, self.pending_frames = raw, None, 0
        elif raw != self.striker:
            if raw == self.pending:
                self.pending_frames += 1
            else:
                self.pending, self.pending_frames = raw, 1
            wait = YIELD_FRAMES if self.striker == me else SWITCH_FRAMES
            if self.pending_frames >= wait:
                self.striker, self.pending, self.pending_frames = raw, None, 0
        else:
            self.pending, self.pending_frames = None, 0
        return self.striker
