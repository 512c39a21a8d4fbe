"""Friction grasps: masses and coefficients of the scene, the grip check of verification,
and the simulated RG2 holding (or losing) what it grasps."""

from dataclasses import replace

import pytest

from twin.cell import load_cell_config
from twin.errors import SceneError
from twin.materials import DEFAULT_MATERIAL, object_friction, object_mass, pair_friction
from twin.motion.hold import hold_check, hold_problem
from twin.scene import ObjectState, Pose2, object_from_dict

EGGPLANT = ObjectState(
    "eggplant", "eggplant", "ellipsoid", (0.20, 0.07, 0.06), Pose2(-0.15, -0.05, 0.0)
)
PLANK = ObjectState("plank", "plank", "box", (0.24, 0.03, 0.03), Pose2(-0.15, -0.05, 0.0), mass=0.1)


def _entry(**kw):
    d = {
        "id": "jar",
        "label": "jar",
        "shape": "cylinder",
        "size": [0.07, 0.07, 0.1],
        "pose": [0, 0, 0],
    }
    return {**d, **kw}


def test_friction_and_mass_come_from_the_scene_or_the_label():
    jar = object_from_dict(_entry(friction=0.3, mass=0.5))
    assert (object_friction(jar), object_mass(jar)) == (0.3, 0.5)
    assert object_from_dict(_entry(friction=0.3)).to_yaml()["friction"] == 0.3
    # The label's material: a jar is glass-like, "small bowl" is a bowl, a stone the default.
    assert object_friction(object_from_dict(_entry())) == 0.4
    assert object_friction(object_from_dict(_entry(label="small bowl"))) == 0.4
    assert object_friction(object_from_dict(_entry(label="stone"))) == DEFAULT_MATERIAL.friction
    for bad in (-0.1, 2.0, "high", True):
        with pytest.raises(SceneError, match="'friction': must be a Coulomb coefficient"):
            object_from_dict(_entry(friction=bad))


def test_drakes_combination_of_two_coefficients():
    assert pair_friction(0.5, 0.5) == pytest.approx(0.5)
    assert pair_friction(0.1, 1.0) == pytest.approx(2 * 0.1 / 1.1)


def test_a_grip_that_cannot_carry_the_weight_is_refused_with_its_figures():
    cell = load_cell_config()
    heavy = replace(EGGPLANT, mass=1.5, friction=0.1)
    check = hold_problem(heavy, cell)
    assert check is not None and not check.lifts
    # mu (0.1 against the 1.0 pads: 0.18) * 2 * 20 N = 7.3 N < 1.5 kg * g * 1.5.
    assert check.force_n == cell.gripper.force_n == 20.0
    assert check.carry_n == pytest.approx(pair_friction(0.1, 1.0) * 40.0)
    assert check.weight_n == pytest.approx(1.5 * 9.81)
    assert "cannot hold 'eggplant'" in check.describe() and "7.3 N" in check.describe()
    assert hold_problem(EGGPLANT, cell) is None
    # A stronger grip (the cell's force) carries what 20 N cannot.
    strong = replace(cell, gripper=replace(cell.gripper, force_n=40.0))
    assert hold_check(replace(EGGPLANT, mass=1.5, friction=0.3), cell).ok is False
    assert hold_check(replace(EGGPLANT, mass=1.5, friction=0.3), strong).ok is True


def test_a_grasp_far_off_a_heavy_objects_centre_is_not_offered():
    from twin.motion.choice import GraspRefusal, _holding
    from twin.motion.grasp import grasp_candidates

    cell = load_cell_config()
    light = _holding(PLANK, grasp_candidates(PLANK), cell)
    assert any(abs(g.offset_m) > 0.09 for g in light)
    heavy = replace(PLANK, mass=0.5)
    kept = _holding(heavy, grasp_candidates(heavy), cell)
    assert kept and all(abs(g.offset_m) < 0.09 for g in kept)
    assert all(hold_check(heavy, cell, offset_m=g.offset_m).ok for g in kept)
    with pytest.raises(GraspRefusal) as e:
        _holding(replace(heavy, mass=2.0), grasp_candidates(heavy), cell)
    assert e.value.failure.reason == "hold" and e.value.failure.hold.mass_kg == 2.0


def test_verification_refuses_an_object_the_grip_cannot_hold():
    from twin.scene import Scene, Workspace
    from twin.verification.twin_verifier import TwinVerifier

    heavy = replace(EGGPLANT, mass=1.5, friction=0.1)
    scene = Scene(name="heavy", workspace=Workspace(), objects=(heavy,))
    why = TwinVerifier().refusal_before_proposing(scene, ["eggplant"])
    assert why is not None and "cannot hold 'eggplant'" in why
    assert TwinVerifier().refusal_before_proposing(scene.replaced(EGGPLANT), ["eggplant"]) is None


@pytest.mark.parametrize(
    "truth, offset, slips",
    [
        # Believed 0.26 kg, really 1.5 kg of friction 0.1: it stays on the table.
        (replace(EGGPLANT, mass=1.5, friction=0.1), None, True),
        # A plank held 96 mm off its centre: 0.1 kg is held, 0.5 kg turns in the fingers.
        (PLANK, 0.096, False),
        (replace(PLANK, mass=0.5), 0.096, True),
    ],
    ids=["heavy-slippery", "off-centre-light", "off-centre-heavy"],
)
def test_the_simulated_grip_holds_by_friction_and_a_slip_is_reported(truth, offset, slips):
    from twin.testing.grip import run_grip

    believed = replace(truth, mass=0.1, friction=None)
    goal = Pose2(0.20, -0.05, 0.0)
    run = run_grip(believed, truth, goal, offset_m=offset)
    reported = [s.object_id for s in run.result.slips]
    assert reported == ([truth.id] if slips else [])
    assert run.result.to_json()["slips"] == [s.to_json() for s in run.result.slips]
    if slips and offset is None:
        # Left where it was: the fingers closed and lifted without it.
        assert run.position_error_m > 0.3
        assert any("slipped in the grip" in e.event for e in run.result.log)
    if not slips:
        assert run.position_error_m < 0.01 and run.yaw_error_deg < 5.0
    if slips and offset is not None:
        assert run.result.slips[0].turn_deg > 5.0


def test_the_verifiers_finding_of_a_grip_too_weak_carries_its_figures():
    from twin.motion.choice import GraspFailure
    from twin.verification.reach import finding_of

    check = hold_check(replace(EGGPLANT, mass=1.5, friction=0.1), load_cell_config())
    failure = GraspFailure("eggplant", "hold", None, None, None, None, check.describe(), hold=check)
    found = dict(finding_of(failure).numbers)
    assert finding_of(failure).reason == "hold"
    assert found["mass_kg"] == 1.5 and found["carry_n"] == pytest.approx(check.carry_n)
    assert found["weight_n"] == pytest.approx(1.5 * 9.81)
