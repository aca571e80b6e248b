#!/usr/bin/python3
"""Runs a localisation scenario in the simulator and evaluates it with loc_eval.

  utils/localisation/run_tour.py [--scenario S.scn] [--duration S] [--out DIR] [--filter Full|Diagonal]
                                 [--putdown S] [--runswift-arg ARG ...] [-- extra simulator args]

The simulator is run with --attach and every robot's runswift started here, with the
localisation log and the chosen filter (config/vision/sim.ctable, as the simulator gives it).
Writes DIR/truth.csv, DIR/estimates.csv (robot 0; DIR/estimates-r<i>.csv for robot i > 0),
DIR/tour.png (tour-r<i>.png) and prints loc_eval's figures for each robot. loc_eval takes the
DCM clock's offset from the truth file (its dcm_offset_us line), so the estimates compare with
the ground truth exactly. Also DIR/camera_truth.csv (the simulator's --camera-truth: every
rendered frame's true camera pose) and DIR/kinematics.csv (runswift's kinematics.logfile: each
frame's camera pose from the legs and from the IMU), which camera_pose_error.py compares.
"""
import argparse, os, shlex, subprocess, sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.environ.get("RUNSWIFT_BUILD_DIR", os.path.join(ROOT, "build"))

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenario", default=os.path.join(ROOT, "config/simulator/scenarios/loc_tour.scn"))
    ap.add_argument("--duration", type=float)
    ap.add_argument("--out", default="/tmp/loc-tour")
    ap.add_argument("--filter", default="Full", choices=["Full", "Diagonal"])
    ap.add_argument("--putdown", type=float)
    ap.add_argument("--runswift-arg", action="append", default=[],
                    help="one more runswift argument (repeat: --runswift-arg=--kinematics.torso --runswift-arg=imu)")
    ap.add_argument("--no-eval", action="store_true", help="run only; print loc_eval's command")
    ap.add_argument("rest", nargs="*", help="more simulator arguments (after --)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    truth = os.path.join(a.out, "truth.csv")
    def est(i):
        return os.path.join(a.out, "estimates.csv" if i == 0 else "estimates-r%d.csv" % i)
    def kin(i):
        return os.path.join(a.out, "kinematics.csv" if i == 0 else "kinematics-r%d.csv" % i)
    def png(i):
        return os.path.join(a.out, "tour.png" if i == 0 else "tour-r%d.png" % i)
    for i in range(8):
        if os.path.exists(est(i)):
            os.remove(est(i))
    cmd = [os.path.join(BUILD, "utils/simulator/simulator"), "--scenario", a.scenario, "--attach", "--truth", truth,
           "--camera-truth", os.path.join(a.out, "camera_truth.csv")]
    if a.duration:
        cmd += ["--duration", str(a.duration)]
    cmd += a.rest
    sim = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    runswifts = []
    out = []
    for line in sim.stdout:
        out.append(line)
        if "/robot/runswift " in line:  # one command per robot, in robot order
            i = len(runswifts)
            args = shlex.split(line.strip())
            args = [x.replace("bhuman2009.ctable", "sim.ctable") for x in args]
            args += ["--localisation.logfile", est(i), "--localisation.filter", a.filter,
                     "--kinematics.logfile", kin(i)] + a.runswift_arg
            log = os.path.join(a.out, "runswift.out" if i == 0 else "runswift-r%d.out" % i)
            runswifts.append(subprocess.Popen(args, cwd=ROOT, stdout=open(log, "w"), stderr=subprocess.STDOUT))
    sim.wait()
    for r in runswifts:
        try:
            r.wait(timeout=20)
        except subprocess.TimeoutExpired:
            r.terminate()
            r.wait()
    sys.stdout.write("".join(out[-8:]))
    status = 0
    for i in range(len(runswifts)):
        ev = [os.path.join(BUILD, "utils/localisation/loc_eval"), "--truth", truth, "--estimates", est(i),
              "--png", png(i), "--robot", str(i)]
        if a.putdown is not None:
            ev += ["--putdown", str(a.putdown)]
        if a.no_eval:
            print(" ".join(ev))
            continue
        if len(runswifts) > 1:
            print("robot%d:" % i, flush=True)
        status |= subprocess.call(ev)
    return status

if __name__ == "__main__":
    sys.exit(main())
