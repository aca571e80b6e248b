import math

from cpp_names import action_names, camera_names, game_states
from fake_world import FIELD, FakeWorld
from roles import kickoff
from roles.game_controller import GameController
import registry


def run_state(state, pose=(-1000.0, 0.0, 0.0), player=2, seconds=1.0, **kw):
    w = FakeWorld(ball=(0.0, 0.0), state=state, **kw)
    gc = GameController()
    w.add(player, pose, gc)
    w.run(seconds)
    return w, gc


def test_states_are_cpp_names():
    assert {"INITIAL", "READY", "SET", "PLAYING", "FINISHED"} <= set(game_states())
    assert {"STAND", "WALK", "FAST", "KICK"} <= set(action_names())
    assert set(camera_names()) == {"top", "bottom"}


def test_initial_set_finished_stand_still():
    for state in ("INITIAL", "SET", "FINISHED"):
        w, gc = run_state(state)
        r = w.robots[0]
        assert r.last.body.action == "STAND", state
        assert r.pose[:2] == [-1000.0, 0.0], state


def test_penalised_stands_head_still_then_relocalises():
    w, gc = run_state("PLAYING")
    w.game.penalised = True
    w.run(1)
    r = w.robots[0]
    assert r.last.body.action == "STAND" and r.last.head.relative and r.last.head.yaw == 0
    w.game.penalised = False
    w.run(0.5)
    assert gc.role == "relocalise" and r.last.body.action == "STAND"
    w.run(4)
    assert gc.role != "relocalise"


def test_ready_walks_to_legal_kickoff_positions():
    for kicking in (True, False):
        w = FakeWorld(ball=(0.0, 0.0), state="READY", kickoff_ours=kicking)
        starts = {1: (-500.0, 1900.0, -1.5), 2: (-2000.0, -1900.0, 1.5), 3: (-300.0, -1900.0, 1.5)}
        for p, s in starts.items():
            w.add(p, s, GameController())
        w.run(45)
        for r in w.robots:
            role = r.skill.role.replace("ready-", "")
            assert kickoff.legal(w.world_for(r), r.pose, role), (kicking, r.player, role, r.pose)
            assert r.last.body.action == "STAND", (r.player, r.pose, r.last.body)
        striker = [r for r in w.robots if r.skill.role == "ready-striker"]
        assert len(striker) == 1
        in_circle = math.hypot(*striker[0].pose[:2]) < FIELD.CENTER_CIRCLE_RADIUS
        assert in_circle == kicking


def test_registry_knows_the_skills_and_refuses_others():
    assert set(registry.SKILLS) >= {"GameController", "Striker", "Goalie", "Supporter", "PenaltyShooter"}
    try:
        registry.create("Strikr")
    except ValueError as e:
        assert "Strikr" in str(e)
    else:
        raise AssertionError("an unknown skill was accepted")
