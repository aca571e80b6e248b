#!/usr/bin/python3
"""How far vision's posts are from the true ones (issue 13), from a run_tour.py output.

  utils/localisation/observation_error.py DIR [DIR ...] [--skip S]

Reads DIR/estimates.csv (runswift's localisation.logfile: per cycle the first post vision
gave, its distance post0_d and heading post0_h, robot-relative) and DIR/truth.csv (the robot's
true pose). Each post is matched with the true post (2975, +-700 mm, either goal) nearest to
where the observation puts it from the true pose, and its distance error (observed - true) is
binned by the true distance: mean, sd and RMSE in mm, and the heading error's RMSE in degrees.
It also prints the share of observation updates the filter rejected as outliers (the log's last
'outliers' over 'updates'). Frames while the robot is down and the first --skip seconds are left
out. Nothing is asserted: a tool that prints figures.
"""
import argparse, bisect, csv, math, os, sys

POSTS = [(sx * 2975.0, sy * 700.0) for sx in (1, -1) for sy in (1, -1)]


def fail(msg):
    sys.exit("observation_error: " + msg)


def truth(path):
    off, times, poses = None, [], []
    try:
        f = open(path)
    except OSError as e:
        fail("cannot read %s: %s" % (path, e.strerror))
    with f:
        for line in f:
            if line.startswith("#"):
                if "dcm_offset_us=" in line:
                    off = int(line.split("=")[1].split()[0])
                continue
            p = line.rstrip("\n").split(",")
            if len(p) < 9 or p[1] != "robot0":
                continue
            times.append(int(p[0]))
            poses.append((float(p[2]), float(p[3]), float(p[5]), p[8] == "1"))
    if off is None or not times:
        fail("%s: no '# dcm_offset_us=' line or no robot0 rows" % path)
    return off, times, poses


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dirs", nargs="+")
    ap.add_argument("--skip", type=float, default=3.0)
    a = ap.parse_args()
    for d in a.dirs:
        off, times, poses = truth(os.path.join(d, "truth.csv"))
        try:
            rows = list(csv.DictReader(open(os.path.join(d, "estimates.csv"))))
        except OSError as e:
            fail("cannot read %s: %s" % (os.path.join(d, "estimates.csv"), e.strerror))
        if not rows or "post0_d" not in rows[0]:
            fail("%s: no rows or no post0_d column" % os.path.join(d, "estimates.csv"))
        bins = {}
        last = None
        for r in rows:
            last = r
            if not r["post0_d"]:  # no post this cycle
                continue
            d_obs, h_obs = float(r["post0_d"]), float(r["post0_h"])
            t = int(r["time_us"]) - off
            if t < a.skip * 1e6:
                continue
            i = min(len(times) - 1, bisect.bisect_left(times, t))
            x, y, th, fallen = poses[i]
            if fallen:
                continue
            ox, oy = x + d_obs * math.cos(th + h_obs), y + d_obs * math.sin(th + h_obs)
            px, py = min(POSTS, key=lambda p: math.hypot(p[0] - ox, p[1] - oy))
            d_true = math.hypot(px - x, py - y)
            h_true = math.atan2(py - y, px - x) - th
            dh = (h_obs - h_true + math.pi) % (2 * math.pi) - math.pi
            b = min(int(d_true // 1000), 6)
            bins.setdefault(b, []).append((d_obs - d_true, dh))
        u, o = int(last["updates"]), int(last["outliers"])
        print("%s: %d updates, %d outliers (%.1f %% of the updates; %.1f %% of all tried)"
              % (d, u, o, 100.0 * o / max(1, u), 100.0 * o / max(1, u + o)))
        for b in sorted(bins):
            v = bins[b]
            n = len(v)
            m = sum(e for e, _ in v) / n
            sd = math.sqrt(sum((e - m) ** 2 for e, _ in v) / n)
            rm = math.sqrt(sum(e * e for e, _ in v) / n)
            hr = math.degrees(math.sqrt(sum(h * h for _, h in v) / n))
            print("  posts %d-%d m: %5d seen, distance error mean %7.1f sd %7.1f RMSE %7.1f mm; heading RMSE %5.2f deg"
                  % (b, b + 1, n, m, sd, rm, hr))


if __name__ == "__main__":
    main()
