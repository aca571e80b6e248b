#!/usr/bin/python3
"""motion_plot: PNG time series of a walk recording, as the 2010 team tuned FastWalk (§6.8.5:
plots of the CoP, the accelerometer, the lift and the step time found the stride bug of Fig 6.19
and the turn-at-speed instability of Fig 6.20/6.21).

    motion_scenarios turnatspeed --record /tmp/walk.csv
    utils/motion/motion_plot.py /tmp/walk.csv -o /tmp/walk.png [--from 3 --to 8]

The recording is the CSV that motion_scenarios --record writes (utils/motion/Recorder.hpp): one
row per 10 ms cycle. Panels, sharing the time axis, the left foot's swing phases shaded:
  1. coronal CoP, raw and filtered: its zero crossings re-time the gait (§6.8.4);
  2. sagittal CoP and the x-accelerometer: what the sagittal feedback acts on, and the feedback;
  3. the swing feet's lift;
  4. the step time and the walk's forward, left and turn (per step);
  5. the torso's height and tilt (a fall shows here first).
"""
import argparse
import csv
import sys

REQUIRED = ["t_s", "left_phase", "cop_x_mm", "cop_y_mm", "fil_cop_y_mm", "acc_x_ms2", "feedback_rad",
            "lift_l_mm", "lift_r_mm", "last_step_s", "forward", "left", "turn", "torso_z_mm"]


def fail(message):
    sys.stderr.write("motion_plot: " + message + "\n")
    sys.exit(2)


def legend(ax, twin=None):
    """The panel's legend in its upper right, holding the lines of its twin axis (twinx) too."""
    if twin is None:
        ax.legend(loc="upper right", fontsize=8)
        return
    lines = ax.get_lines() + twin.get_lines()
    ax.legend(lines, [l.get_label() for l in lines], loc="upper right", fontsize=8)


def read(path, t_from, t_to):
    try:
        f = open(path, newline="")
    except OSError as e:
        fail("cannot read %s: %s" % (path, e.strerror))
    with f:
        rows = csv.reader(f)
        header = next(rows, None)
        if header is None:
            fail("%s is empty" % path)
        missing = [c for c in REQUIRED if c not in header]
        if missing:
            fail("%s:1: not a walk recording: no column %s" % (path, ", ".join(missing)))
        cols = {name: [] for name in header}
        for line, row in enumerate(rows, start=2):
            if len(row) != len(header):
                fail("%s:%d: %d fields, the header has %d" % (path, line, len(row), len(header)))
            try:
                values = [float(v) for v in row]
            except ValueError:
                fail("%s:%d: a field is not a number" % (path, line))
            t = values[0]
            if (t_from is not None and t < t_from) or (t_to is not None and t > t_to):
                continue
            for name, v in zip(header, values):
                cols[name].append(v)
    if not cols["t_s"]:
        fail("%s: no rows in the chosen time window" % path)
    return cols


def shade_phases(ax, t, left_phase):
    # The left foot swings while left_phase is 1: shade those spans.
    start = None
    for i, lp in enumerate(left_phase):
        if lp > 0.5 and start is None:
            start = t[i]
        elif lp <= 0.5 and start is not None:
            ax.axvspan(start, t[i], color="0.92", lw=0)
            start = None
    if start is not None:
        ax.axvspan(start, t[-1], color="0.92", lw=0)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("recording", help="CSV written by motion_scenarios --record")
    p.add_argument("-o", "--output", help="PNG to write (default: the recording's name with .png)")
    p.add_argument("--from", dest="t_from", type=float, help="first second to plot")
    p.add_argument("--to", dest="t_to", type=float, help="last second to plot")
    p.add_argument("--title", help="title of the figure (default: the recording's file name)")
    a = p.parse_args()
    out = a.output or (a.recording.rsplit(".", 1)[0] + ".png")
    c = read(a.recording, a.t_from, a.t_to)

    import matplotlib
    matplotlib.use("Agg")  # no display: write the file only
    import matplotlib.pyplot as plt

    t = c["t_s"]
    fig, axes = plt.subplots(5, 1, sharex=True, figsize=(12, 13))
    fig.suptitle(a.title or a.recording)
    for ax in axes:
        shade_phases(ax, t, c["left_phase"])
        ax.grid(True, lw=0.3)

    ax = axes[0]
    ax.plot(t, c["cop_y_mm"], lw=0.6, color="0.6", label="coronal CoP")
    ax.plot(t, c["fil_cop_y_mm"], lw=1.2, color="C0", label="filtered (gait sync, §6.8.4)")
    ax.axhline(0, color="k", lw=0.5)
    ax.set_ylabel("CoP y, mm\n(+ left foot)")
    legend(ax)

    ax = axes[1]
    ax.plot(t, c["cop_x_mm"], lw=0.8, color="C1", label="sagittal CoP, mm")
    ax.set_ylabel("CoP x, mm")
    ax2 = ax.twinx()
    ax2.plot(t, c["acc_x_ms2"], lw=0.8, color="C2", label="x-accelerometer, m/s²")
    ax2.plot(t, [v * 100 for v in c["feedback_rad"]], lw=0.8, color="C3", label="hip feedback, rad × 100")
    ax2.set_ylabel("m/s², rad × 100")
    legend(ax, ax2)

    ax = axes[2]
    ax.plot(t, c["lift_l_mm"], lw=1, color="C0", label="left foot")
    ax.plot(t, c["lift_r_mm"], lw=1, color="C3", label="right foot")
    ax.set_ylabel("lift, mm")
    legend(ax)

    ax = axes[3]
    ax.plot(t, c["last_step_s"], lw=1, color="k", label="last step, s")
    ax.set_ylabel("step time, s")
    ax2 = ax.twinx()
    ax2.plot(t, c["forward"], lw=1, color="C0", label="forward, mm/step")
    ax2.plot(t, c["left"], lw=1, color="C1", label="left, mm/step")
    ax2.plot(t, [v * 100 for v in c["turn"]], lw=1, color="C2", label="turn, rad/step × 100")
    ax2.set_ylabel("walk, per step")
    legend(ax, ax2)

    ax = axes[4]
    ax.plot(t, c["torso_z_mm"], lw=1, color="k", label="torso height, mm")
    ax.set_ylabel("torso z, mm")
    if "tilt_pitch_rad" in c:
        ax2 = ax.twinx()
        ax2.plot(t, [v * 57.2958 for v in c["tilt_pitch_rad"]], lw=0.8, color="C1", label="tilt pitch, deg")
        ax2.plot(t, [v * 57.2958 for v in c.get("tilt_roll_rad", [])], lw=0.8, color="C2", label="tilt roll, deg")
        ax2.set_ylabel("deg")
        legend(ax, ax2)
    else:
        legend(ax)
    ax.set_xlabel("simulated time, s (shaded: left foot swinging)")

    fig.tight_layout()
    try:
        fig.savefig(out, dpi=90)
    except OSError as e:
        fail("cannot write %s: %s" % (out, e.strerror))
    print("motion_plot: %d cycles, %.2f .. %.2f s -> %s" % (len(t), t[0], t[-1], out))


if __name__ == "__main__":
    main()
