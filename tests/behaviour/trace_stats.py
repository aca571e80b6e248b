#!/usr/bin/python3
"""What a striker spent its time on, from behaviour traces (behaviour.trace, one line a tick;
score_bench.sh keeps one a trial as trace<seed>.txt): per trace the seconds in each play, the
seconds with the ball lost (the ball skill scanning or looking), the kicks started and, from
each kick's start, the seconds until the ball, lost meanwhile, was seen again. Totals over all the traces given.
  tests/behaviour/trace_stats.py WORKDIR/trace*.txt [--until-goal WORKDIR]
--until-goal: count each trial only up to its goal (t<seed>.csv, the ground truth, in WORKDIR),
since a trace goes on for the whole trial."""
import argparse
import collections
import os
import re
import sys

GOAL_X, POST_Y = 3000.0, 700.0   # FieldGeometry.hpp GOAL_LINE_X, GOAL_POST_Y


def goal_time(truth):
    for line in open(truth):
        if line.startswith('#') or line.startswith('time_us'):
            continue
        f = line.split(',')
        if f[1] == 'ball' and float(f[2]) > GOAL_X and abs(float(f[3])) < POST_Y:
            return int(f[0]) / 1e6
    return None


def parse(path, until=None):
    plays = collections.Counter()
    lost = 0.0
    kicks = 0
    refind = []
    last_t = None
    phase = None
    kick_start = None
    gone = False
    for line in open(path):
        m = re.match(r"([0-9.]+) pose .* seen-(\d+) game \S+ \S+ \| (.*) \| (\S+)", line)
        if not m:
            continue
        t = float(m.group(1))
        if until is not None and t > until:
            break
        seen = int(m.group(2))
        desc = m.group(3)
        dt = 0.0 if last_t is None else min(t - last_t, 0.2)
        last_t = t
        pm = re.search(r"play=(\S+)", desc)
        plays[pm.group(1) if pm else "-"] += dt
        sm = re.search(r"ball\[state=(\w+)\]", desc)
        if sm and sm.group(1) in ("scan", "look"):
            lost += dt
        km = re.search(r"kick\[phase=(\w+)\]", desc)
        p = km.group(1) if km else None
        if p == "kick" and phase != "kick":
            kicks += 1
            kick_start, gone = t, False
        if kick_start is not None:
            if seen > 0:
                gone = True
            elif gone:
                refind.append(t - kick_start)
                kick_start = None
        phase = p
    return plays, lost, kicks, refind, last_t or 0.0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("traces", nargs="+")
    ap.add_argument("--until-goal", metavar="WORKDIR")
    a = ap.parse_args()
    total_plays = collections.Counter()
    total = dict(lost=0.0, kicks=0, time=0.0)
    refinds = []
    for path in a.traces:
        if not os.path.exists(path):
            sys.exit("trace_stats: no trace %s" % path)
        until = None
        if a.until_goal:
            seed = re.search(r"trace(\d+)\.txt$", path)
            truth = os.path.join(a.until_goal, "t%s.csv" % seed.group(1)) if seed else None
            if truth is None or not os.path.exists(truth):
                sys.exit("trace_stats: no ground truth for %s in %s" % (path, a.until_goal))
            until = goal_time(truth)
        plays, lost, kicks, refind, end = parse(path, until)
        total_plays.update(plays)
        total["lost"] += lost
        total["kicks"] += kicks
        total["time"] += end
        refinds += refind
        print("%s: %.1f s%s; lost %.1f s; %d kicks; seen again after a kick %s; plays %s" % (
            os.path.basename(path), end, " (goal)" if until else "", lost, kicks,
            " ".join("%.1f" % r for r in refind) or "-",
            ", ".join("%s %.1f" % kv for kv in sorted(plays.items(), key=lambda kv: -kv[1]))))
    refinds.sort()
    print("all: %.1f s; lost %.1f s; %d kicks; seen again after a kick median %s s (%d); plays %s" % (
        total["time"], total["lost"], total["kicks"],
        "%.1f" % refinds[len(refinds) // 2] if refinds else "-", len(refinds),
        ", ".join("%s %.1f" % kv for kv in sorted(total_plays.items(), key=lambda kv: -kv[1]))))


if __name__ == "__main__":
    main()
