"""Small plane geometry in the report's frames (Appendix A): field mm with +x towards the
opponent goal, robot-relative mm with x forward and y left, angles rad anticlockwise."""
import math


def normalise(a):
    """Angle in (-pi, pi]."""
    a = math.remainder(a, 2 * math.pi)
    return a + 2 * math.pi if a <= -math.pi else a


def clamp(v, lo, hi):
    return lo if v < lo else hi if v > hi else v


def to_relative(pose, x, y):
    """A field point in the robot frame of pose (x, y, theta)."""
    dx, dy = x - pose[0], y - pose[1]
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return (c * dx + s * dy, -s * dx + c * dy)


def to_field(pose, rx, ry):
    """A robot-relative point in the field frame."""
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return (pose[0] + c * rx - s * ry, pose[1] + s * rx + c * ry)


def dist(a, b):
    return math.hypot(a[0] - b[0], a[1] - b[1])


def bearing(a, b):
    """Direction from point a to point b, rad."""
    return math.atan2(b[1] - a[1], b[0] - a[0])
