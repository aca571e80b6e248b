#!/usr/bin/python3
"""Issue 14's "no robot stuck for more than 30 s": reads a match's results file (the simulator's
--results, whose paths sample the ball and every robot every 0.1 s of PLAYING) and prints, per
robot, the longest time it was stuck: within STILL_MM of one point while another robot was
within TANGLE_MM of it (two robots pushing into each other, or one walking into a standing
one), and, for reference, the longest time it kept still at all (a goalie or a supporter in
place keeps still legitimately). Time a robot is penalised (lifted out, waiting at the side
line; the events' penalty and unpenalised) counts for neither.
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


def playing_intervals(events):
    """[[(start, end), ...] per half] of PLAYING in simulated time, from the state events."""
    halves, start = [[]], None
    for e in events:
        if e.get("kind") != "state":
            continue
        if start is not None:
            halves[-1].append((start, e["t"]))
            start = None
        if e["detail"] == "PLAYING":
            start = e["t"]
        elif e["detail"] == "FINISHED" and len(halves) < 2:
            halves.append([])
    if start is not None:
        halves[-1].append((start, float("inf")))
    return halves


def sample_times(intervals, n, dt):
    """The simulated time of each of n path samples taken every dt s of PLAYING."""
    out = []
    for a, b in intervals:
        t = a
        while len(out) < n and t < b:
            out.append(t)
            t += dt
    return out + [float("inf")] * (n - len(out))


def penalised_at(events, robot):
    spans, since = [], None
    for e in events:
        if e.get("robot") != robot:
            continue
        if e["kind"] == "penalty" and since is None:
            since = e["t"]
        elif e["kind"] == "unpenalised" and since is not None:
            spans.append((since, e["t"]))
            since = None
    if since is not None:
        spans.append((since, float("inf")))
    return lambda t: any(a <= t < b for a, b in spans)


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
        events = r.get("events", [])
        intervals = playing_intervals(events)
    except (OSError, ValueError, KeyError, TypeError) as e:
        sys.exit("match_stuck: %s: not a match results file (%s)" % (a.results, e))
    # A penalised robot waits off the field (lifted, then at the side line): neither it nor a
    # robot beside it is stuck then.
    penalised = [penalised_at(events, k) for k in range(len(robots))]
    worst = 0.0
    for k, rob in enumerate(robots):
        stuck = still = 0.0
        for h, rows in enumerate(halves):
            times = sample_times(intervals[h] if h < len(intervals) else [], len(rows), dt)
            me = [tuple(row[k + 1]) for row in rows]
            on = [not penalised[k](t) for t in times]
            others = [[tuple(row[j + 1]) for j in range(len(robots)) if j != k and not penalised[j](times[i])]
                      for i, row in enumerate(rows)]
            tangled = lambda i: on[i] and any(math.dist(me[i], o) < TANGLE_MM for o in others[i])
            stuck = max(stuck, longest(me, dt, tangled))
            still = max(still, longest(me, dt, lambda i: on[i]))
        if a.team is None or rob["team"] == a.team:
            worst = max(worst, stuck)
        print("robot%d (%s %d): longest stuck against a robot %.1f s; longest still %.1f s"
              % (k, rob["team"], rob["player"], stuck, still))
    print("match_stuck: worst %.1f s%s (limit %.0f s)" % (worst, " of team " + a.team if a.team else "", a.limit))
    return 1 if worst > a.limit else 0


if __name__ == "__main__":
    sys.exit(main())
