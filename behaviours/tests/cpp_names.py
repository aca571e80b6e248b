"""The C++ definitions the behaviours rely on, read from the headers themselves, so the fake
world of the tests never holds a hand-made copy (robot/types/FieldGeometry.hpp,
robot/types/ActionCommand.cpp, robot/gamecontroller/GameInfo.cpp,
robot/perception/kinematics/CameraIntrinsics.hpp)."""
import os
import re
import types

ROBOT = os.path.join(os.path.dirname(__file__), "..", "..", "robot")


def _read(rel):
    with open(os.path.join(ROBOT, rel)) as f:
        return f.read()


def field_constants():
    """FieldGeometry.hpp's `inline constexpr float NAME = expr;` evaluated in order."""
    ns = {}
    for name, expr in re.findall(r"inline constexpr float (\w+) = ([^;]+);", _read("types/FieldGeometry.hpp")):
        ns[name] = float(eval(expr, {"__builtins__": {}}, dict(ns)))
    return types.SimpleNamespace(**ns)


def _string_array(text, var):
    m = re.search(var + r"\s*=\s*\{(.*?)\};", text, re.S)
    return re.findall(r'"([^"]*)"', m.group(1))


def action_names():
    return _string_array(_read("types/ActionCommand.cpp"), "kNames")


def game_states():
    return _string_array(_read("gamecontroller/GameInfo.cpp"), "kStates")


def game_phases():
    return _string_array(_read("gamecontroller/GameInfo.cpp"), "kPhases")


def camera_names():
    m = re.search(r'cameraName\(Camera c\) \{ return c == Camera::Top \? "(\w+)" : "(\w+)"', 
                  _read("perception/kinematics/CameraIntrinsics.hpp"))
    return [m.group(1), m.group(2)]
