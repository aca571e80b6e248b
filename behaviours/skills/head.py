"""Head aiming: the head angles that put a robot-relative ground point in the image centre,
and which camera sees it (§7.5.2: "switching criteria ... based on the body obstruction zones
and the distance/heading of the ball").

The Nao V3 cameras (§4.3, URDF): the top camera looks straight out, the bottom one 40 deg
down, both about 460-510 mm above the ground when standing. HeadPitch reaches -0.67 (up) to
0.51 rad (down); HeadYaw +-2.08 rad, less where a shoulder covers the lens.
"""
import math

from geometry import clamp

BOTTOM_TILT = math.radians(40)
CAMERA_HEIGHT_MM = 480
# Half the vertical field of view: 44.1 deg across 640 px (CameraIntrinsics.hpp), so
# atan(240/320 tan 22.05 deg) = 16.9 deg over 480 rows.
VFOV_HALF = math.atan(0.75 * math.tan(0.76947285 / 2))
PITCH_MIN, PITCH_MAX = -0.6, 0.5
YAW_MAX = 2.0

# Body-occlusion zones (§7.5.2, measured on the robot in 2010 with a ball and a tape): in the
# bottom camera the chest and feet hide a ball closer than NEAR_HIDDEN_MM straight ahead, the
# shoulders one beside the robot beyond SHOULDER_YAW. Further than BOTTOM_FAR_MM the bottom
# camera looks too steeply down to keep the ball in view: the top camera takes over, with
# hysteresis so the stream does not flip on a walking robot's rocking.
NEAR_HIDDEN_MM = 120
SHOULDER_YAW = 1.3
BOTTOM_FAR_MM = 1100
TOP_NEAR_MM = 800


def choose_camera(current, rx, ry):
    """The camera that sees a ground point at robot-relative (rx, ry), mm."""
    d = math.hypot(rx, ry)
    if current == "bottom":
        return "top" if d > BOTTOM_FAR_MM else "bottom"
    return "bottom" if d < TOP_NEAR_MM else "top"


def aim(rx, ry, camera, height_mm=CAMERA_HEIGHT_MM):
    """(yaw, pitch) that centre the ground point (rx, ry) in `camera`."""
    d = max(1.0, math.hypot(rx, ry))
    yaw = clamp(math.atan2(ry, rx), -YAW_MAX, YAW_MAX)
    down = math.atan2(height_mm, d)           # the ray's angle below the horizon
    tilt = BOTTOM_TILT if camera == "bottom" else 0.0
    pitch = clamp(down - tilt, PITCH_MIN, PITCH_MAX)
    if abs(yaw) > SHOULDER_YAW:               # over the shoulder the head may not pitch down far
        pitch = min(pitch, 0.2)
    return yaw, pitch
