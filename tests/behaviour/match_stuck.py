#!/usr/bin/python3
"""Issue 14's "no robot stuck for more than 30 s": reads a match's results file (the simulator's
--results, whose paths sample the ball and every robot every 0.1 s of PLAYING) and prints, per
robot, the longest time it was stuck: within STILL_MM of one point while another robot was
within TANGLE_MM of it (two robots pushing into each other, or one walking into a standing
one), and, for reference, the longest time it kept still at all (a goalie or a supporter in
place keeps still legitimately; a penalised robot waits at the side line).
  tests/behaviour/match_stuck.py RESULTS.json [--limit 30] [--team red|blue]
Exit status 1 when a robot (of --team, if given: against robots that only stand, the standing
team is "stuck" whenever one walks up to it) was stuck longer than --limit seconds."""
import argparse, json, math, sys

STILL_MM = 100.0
TANGLE_MM = 400.0


def longest(samples, dt, cond):
    """The longest run of samples whose positions stay within STILL_MM of the run's first and
    for which cond(i) holds, in seconds."""
    best = 0.0
    start = None
    for i, p in enumerate(samples):
        if start is not None and (not cond(i) or math.dist(p, samples[start]) > STILL_MM):
            best = max(best, (i - start) * dt)
            start = None
        if start is None and cond(i):
            start = i
    if start is not None:
        best = max(best, (len(samples) - start) * dt)
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results")
    ap.add_argument("--limit", type=float, default=30.0)
    ap.add_argument("--team", choices=("red", "blue"), help="judge this team's robots only")
    a = ap.parse_args()
    try:
        r = json.load(open(a.results))
        dt = float(r["paths"]["period_seconds"])
        halves = r["paths"]["halves"]
        robots = r["robots"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        sys.exit("match_stuck: %s: not a match results file (%s)" % (a.results, e))
    worst = 0.0
    for k, rob in enumerate(robots):
        stuck = still = 0.0
        for rows in halves:
            me = [tuple(row[k + 1]) for row in rows]
            others = [[tuple(row[j + 1]) for j in range(len(robots)) if j != k] for row in rows]
            tangled = lambda i: any(math.dist(me[i], o) < TANGLE_MM for o in others[i])
            stuck = max(stuck, longest(me, dt, tangled))
            still = max(still, longest(me, dt, lambda i: True))
        if a.team is None or rob["team"] == a.team:
            worst = max(worst, stuck)
        print("robot%d (%s %d): longest stuck against a robot %.1f s; longest still %.1f s"
              % (k, rob["team"], rob["player"], stuck, still))
    print("match_stuck: worst %.1f s%s (limit %.0f s)" % (worst, " of team " + a.team if a.team else "", a.limit))
    return 1 if worst > a.limit else 0


if __name__ == "__main__":
    sys.exit(main())
