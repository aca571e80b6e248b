"""What a skill returns (report §7.3): the body, head, LEDs and camera of one Perception cycle.

Plain Python, so skills run against a fake world without runswift. Action, camera and colour
names are the C++ enumerators' names: bridge.py turns a Command into the bound robot.Request
and refuses a name the C++ enum does not have (tests check them against the C++ headers).
Units as the C++ ActionCommand (§6.3.1): mm per step, rad per step, rad, power 0..1.
"""
from dataclasses import dataclass, field


@dataclass
class Body:
    action: str = "STAND"
    forward: float = 0.0   # mm per step (walk) or the ball's position (kick)
    left: float = 0.0      # mm
    turn: float = 0.0      # rad per step (walk) or the kick's direction (kick)
    power: float = 1.0     # 0..1


@dataclass
class Head:
    yaw: float = 0.0        # rad, + left
    pitch: float = 0.0      # rad, + down (the Nao's HeadPitch)
    yaw_speed: float = 0.5  # fraction of the joint's top speed
    pitch_speed: float = 0.5
    relative: bool = False  # add to the present angles


@dataclass
class Leds:
    left_eye: tuple = (False, False, True)
    right_eye: tuple = (False, False, True)
    chest: tuple = (False, False, False)
    left_ear: int = 0x3FF
    right_ear: int = 0x3FF


@dataclass
class Command:
    body: Body = field(default_factory=Body)
    head: Head = field(default_factory=Head)
    leds: Leds = field(default_factory=Leds)
    camera: str = "top"     # the camera to stream next (§7.5.2): kinematics::cameraName


def stand(head=None):
    """Stand still, the head where asked (default: straight ahead)."""
    return Command(body=Body("STAND"), head=head or Head())


def walk(forward, left, turn, action="WALK"):
    return Body(action, float(forward), float(left), float(turn), 1.0)
