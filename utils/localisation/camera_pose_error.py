#!/usr/bin/python3
"""How far runswift's camera pose is from the simulator's true one (issue 13).

  utils/localisation/camera_pose_error.py DIR [--robot I] [--skip S]

DIR is a run_tour.py output: DIR/camera_truth.csv (the simulator's --camera-truth, every
rendered frame's true camera pose), DIR/kinematics.csv (runswift's kinematics.logfile: each
frame's camera pose from the legs, §4.3's flat support foot, from the IMU's torso angles and
fused, kinematics.torso's three ways)
and DIR/truth.csv (for the robot's true heading and its falls). Frames are matched by their DCM
stamp and camera. For each way it prints the error of the camera's pitch (optical axis below the
horizontal; + looks further down than the truth), roll (about the optical axis), yaw relative to
the robot's heading and height: mean, standard deviation, p95 and max of |error|, and what a
pitch error does to a ground point 3 m away. Frames while the robot is down, and the first
--skip seconds (the stand-up), are left out. Nothing is asserted: a tool that prints figures.
"""
import argparse, bisect, csv, math, os, sys


def fail(msg):
    sys.exit("camera_pose_error: " + msg)


def read_csv(path):
    try:
        with open(path) as f:
            rows = [l for l in f if not l.startswith("#")]
    except OSError as e:
        fail("cannot read %s: %s" % (path, e.strerror))
    return list(csv.DictReader(rows))


def truth_track(path, robot):
    """(sorted time_us list, [(heading, fallen)]) and the DCM offset."""
    off = None
    times, vals = [], []
    name = "robot%d" % robot
    try:
        f = open(path)
    except OSError as e:
        fail("cannot read %s: %s" % (path, e.strerror))
    with f:
        for n, line in enumerate(f, 1):
            if line.startswith("#"):
                if "dcm_offset_us=" in line:
                    off = int(line.split("=")[1].split()[0])
                continue
            p = line.rstrip("\n").split(",")
            if p[0] == "time_us" or len(p) < 9 or p[1] != name:
                continue
            try:
                times.append(int(p[0]))
                vals.append((float(p[5]), p[8] == "1"))
            except ValueError:
                fail("%s line %d: not a ground-truth row: %r" % (path, n, line.strip()))
    if off is None:
        fail("%s has no '# dcm_offset_us=' line" % path)
    if not times:
        fail("%s has no rows for %s" % (path, name))
    return times, vals, off


def wrap(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


def stats(errs):
    n = len(errs)
    mean = sum(errs) / n
    sd = math.sqrt(sum((e - mean) ** 2 for e in errs) / n)
    a = sorted(abs(e) for e in errs)
    return mean, sd, a[min(n - 1, int(0.95 * n))], a[-1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir")
    ap.add_argument("--robot", type=int, default=0)
    ap.add_argument("--skip", type=float, default=3.0, help="seconds at the start left out (default 3)")
    a = ap.parse_args()
    kin_name = "kinematics.csv" if a.robot == 0 else "kinematics-r%d.csv" % a.robot
    true_cam = {}
    for r in read_csv(os.path.join(a.dir, "camera_truth.csv")):
        if int(r["robot"]) == a.robot:
            true_cam[(int(r["dcm_us"]), int(r["camera"]))] = r
    times, vals, off = truth_track(os.path.join(a.dir, "truth.csv"), a.robot)
    rows = read_csv(os.path.join(a.dir, kin_name))
    if not rows:
        fail("%s has no frames" % os.path.join(a.dir, kin_name))
    ways = [w for w in ("legs", "imu", "fused") if w + "_pitch_rad" in rows[0]]
    errs = {w: {"pitch": [], "roll": [], "yaw": [], "z": []} for w in ways}
    matched = down = 0
    for r in rows:
        key = (int(r["frame_us"]), int(r["camera"]))
        t = true_cam.get(key)
        if t is None:
            continue
        tu = key[0] - off
        if tu < a.skip * 1e6:
            continue
        i = min(len(times) - 1, max(0, bisect.bisect_left(times, tu)))
        heading, fallen = vals[i]
        if fallen:
            down += 1
            continue
        matched += 1
        for w in ways:
            e = errs[w]
            e["pitch"].append(float(r[w + "_pitch_rad"]) - float(t["pitch_rad"]))
            e["roll"].append(wrap(float(r[w + "_roll_rad"]) - float(t["roll_rad"])))
            e["yaw"].append(wrap(float(r[w + "_yaw_rad"]) - wrap(float(t["yaw_rad"]) - heading)))
            e["z"].append(float(r[w + "_z_mm"]) - float(t["z_mm"]))
    if not matched:
        fail("no frame of %s matches %s (stamps and cameras)" % (kin_name, "camera_truth.csv"))
    print("%s: %d frames matched with the true camera (%d while down left out, first %.1f s skipped)"
          % (a.dir, matched, down, a.skip))
    print("%-5s %-6s %9s %9s %9s %9s" % ("way", "error", "mean", "sd", "p95 |e|", "max |e|"))
    for w in ways:
        for k, unit, scale in (("pitch", "deg", 180 / math.pi), ("roll", "deg", 180 / math.pi),
                               ("yaw", "deg", 180 / math.pi), ("z", "mm", 1.0)):
            m, sd, p95, mx = stats(errs[w][k])
            print("%-5s %-6s %9.3f %9.3f %9.3f %9.3f %s" % (w, k, m * scale, sd * scale, p95 * scale, mx * scale, unit))
        m, sd, p95, _ = stats(errs[w]["pitch"])
        # A ground point at d seen from height h: d = h / tan(a), so dd = (d^2 + h^2) / h * da.
        h, d = 480.0, 3000.0
        print("%-5s pitch p95 at 3 m (camera 480 mm up): %.0f mm of distance" % (w, (d * d + h * h) / h * p95))


if __name__ == "__main__":
    main()
