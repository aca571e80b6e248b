#!/usr/bin/python3
"""Runs a localisation scenario in the simulator and evaluates it with loc_eval.

  utils/localisation/run_tour.py [--scenario S.scn] [--duration S] [--out DIR] [--filter Full|Diagonal]
                                 [--putdown S] [-- extra simulator args]

The simulator starts runswift with config/vision/bhuman2009.ctable (the real robots' colours);
on rendered frames that table gives posts and field edges several metres too far. So the
simulator is run with --attach and runswift started here with config/vision/sim.ctable (trained
on simulated frames), the localisation log and the chosen filter. Writes DIR/truth.csv,
DIR/estimates.csv, DIR/tour.png and prints loc_eval's figures.
"""
import argparse, os, re, shlex, subprocess, sys, time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.environ.get("RUNSWIFT_BUILD_DIR", os.path.join(ROOT, "build"))

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenario", default=os.path.join(ROOT, "config/simulator/scenarios/loc_tour.scn"))
    ap.add_argument("--duration", type=float)
    ap.add_argument("--out", default="/tmp/loc-tour")
    ap.add_argument("--filter", default="Full", choices=["Full", "Diagonal"])
    ap.add_argument("--putdown", type=float)
    ap.add_argument("--no-eval", action="store_true", help="run only; print loc_eval's command")
    ap.add_argument("rest", nargs="*", help="more simulator arguments (after --)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    truth, est, png = (os.path.join(a.out, f) for f in ("truth.csv", "estimates.csv", "tour.png"))
    if os.path.exists(est):
        os.remove(est)
    cmd = [os.path.join(BUILD, "utils/simulator/simulator"), "--scenario", a.scenario, "--attach", "--truth", truth]
    if a.duration:
        cmd += ["--duration", str(a.duration)]
    cmd += a.rest
    sim = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    runswift = None
    out = []
    for line in sim.stdout:
        out.append(line)
        if runswift is None and "/robot/runswift " in line:
            args = shlex.split(line.strip())
            args = [x.replace("bhuman2009.ctable", "sim.ctable") for x in args]
            args += ["--localisation.logfile", est, "--localisation.filter", a.filter]
            runswift = subprocess.Popen(args, cwd=ROOT, stdout=open(os.path.join(a.out, "runswift.out"), "w"),
                                        stderr=subprocess.STDOUT)
    sim.wait()
    if runswift:
        try:
            runswift.wait(timeout=20)
        except subprocess.TimeoutExpired:
            runswift.terminate()
            runswift.wait()
    sys.stdout.write("".join(out[-8:]))
    # The DCM clock starts at 1 s and runs through the start-up cycles (Simulation.hpp).
    cycles = 0
    for line in out:
        m = re.search(r"after (\d+) start-up cycles", line)
        if m:
            cycles = int(m.group(1))
    ev = [os.path.join(BUILD, "utils/localisation/loc_eval"), "--truth", truth, "--estimates", est, "--png", png,
          "--offset", str(1.0 + 0.01 * cycles)]
    if a.putdown is not None:
        ev += ["--putdown", str(a.putdown)]
    if a.no_eval:
        print(" ".join(ev))
        return 0
    return subprocess.call(ev)

if __name__ == "__main__":
    sys.exit(main())
