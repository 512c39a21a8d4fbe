"""Thin, light objects set onto a support with friction grasps (grasp benchmark seeds
1006 and 1007): held by the simulated pads all the way, placed on the support."""

import math

import pytest

from tests.support import moves_plan
from twin.scene import ObjectState, Pose2, Scene, Workspace

PLATE = ObjectState(
    "plate", "plate", "cylinder", (0.2103, 0.2103, 0.0248), Pose2(-0.1608, -0.02, 0.1542), True
)
TRAY = ObjectState(
    "tray", "tray", "box", (0.2954, 0.202, 0.0228), Pose2(-0.1157, -0.0805, 2.7057), True
)
# A 20 g eraser: with one SAP contact point per pad polygon it crept about the pads'
# width axis and flipped out of the fingers in the transfer.
ERASER = ObjectState(
    "eraser", "eraser", "box", (0.052, 0.018, 0.009), Pose2(0.0122, -0.0023, 0.6084)
)
# A 7 mm wrench: held by 1.8 mm of its side it was squeezed out as the fingers closed.
WRENCH = ObjectState(
    "wrench", "wrench", "box", (0.1908, 0.0296, 0.0068), Pose2(0.2394, 0.1381, 1.4497)
)


@pytest.mark.parametrize(
    "obj, support, goal_yaw",
    [(ERASER, PLATE, -1.4155), (WRENCH, TRAY, 2.1192)],
    ids=["eraser-onto-plate", "wrench-onto-tray"],
)
def test_a_thin_light_object_is_held_and_set_onto_a_support(obj, support, goal_yaw):
    from twin.execution.sim import SimExecutor
    from twin.motion.planner import plan_motion
    from twin.station import build_station

    scene = Scene("thin", Workspace(0.70, 0.50), (obj, support))
    goal = Pose2(support.pose.x, support.pose.y, goal_yaw)
    motion = plan_motion(build_station(scene), moves_plan(scene, [(obj.id, goal, support.id)]))
    (pick,) = motion.picks
    # The pads cover 4 mm of the side where the fingertips can stay 3 mm over the table.
    tips = pick.keyframe("grasp").X_TG.translation()[2] - 0.015
    assert obj.height - tips == pytest.approx(min(0.004, obj.height - 0.003), abs=5e-4)
    result = SimExecutor().execute(motion, scene=scene)
    assert result.completed and result.collision_free, result.contacts
    assert result.slips == ()
    got = result.final.get(obj.id)
    assert got.on == support.id
    assert math.hypot(got.pose.x - goal.x, got.pose.y - goal.y) < 0.01
    dyaw = abs((got.pose.yaw - goal.yaw + math.pi / 2) % math.pi - math.pi / 2)
    assert math.degrees(dyaw) < 5.0


# Grasp benchmark seeds 1020, 1027 and 1015: 5 mm objects the fingertips (3 mm over the
# table) hold by 2 mm of their side, squeezed out of or slipping from pads whose contact
# the discrete solver softened ("near rigid" regime, twin.station.SAP_NEAR_RIGID_THRESHOLD),
# and an 8 mm eraser that turned 8 deg in the grip.
COASTER = ObjectState(
    "coaster", "coaster", "cylinder", (0.0928, 0.0928, 0.0052), Pose2(0.1076, -0.1589, -0.4139)
)
USB_STICK = ObjectState(
    "usb_stick", "usb_stick", "box", (0.0512, 0.0165, 0.0050), Pose2(-0.1430, -0.0060, 1.8384)
)
TRAY_1027 = ObjectState(
    "tray", "tray", "box", (0.2495, 0.1778, 0.0233), Pose2(-0.0210, 0.0275, 1.8384), True
)
ERASER_1015 = ObjectState(
    "eraser", "eraser", "box", (0.0521, 0.0214, 0.0084), Pose2(0.2378, 0.0058, -1.1253)
)
PLATE_1015 = ObjectState(
    "plate", "plate", "cylinder", (0.2540, 0.2540, 0.0163), Pose2(0.0866, -0.0663, -1.1253), True
)


@pytest.mark.parametrize(
    "obj, others, goal",
    [
        (COASTER, (), Pose2(-0.0055, 0.0002, 1.2741)),
        (USB_STICK, (TRAY_1027,), Pose2(0.1698, 0.0319, 0.1466)),
        (ERASER_1015, (PLATE_1015,), Pose2(-0.2275, -0.0551, 0.6278)),
    ],
    ids=["coaster-5mm", "usb-stick-5mm", "eraser-8mm-beside-plate"],
)
def test_a_5_mm_object_held_by_2_mm_of_its_side_is_placed(obj, others, goal):
    from twin.execution.sim import SimExecutor
    from twin.motion.planner import plan_motion
    from twin.station import build_station

    scene = Scene("thin", Workspace(0.70, 0.50), (obj, *others))
    motion = plan_motion(build_station(scene), moves_plan(scene, [(obj.id, goal, None)]))
    result = SimExecutor().execute(motion, scene=scene)
    assert result.completed and result.collision_free, result.contacts
    assert result.slips == ()
    got = result.final.get(obj.id)
    assert math.hypot(got.pose.x - goal.x, got.pose.y - goal.y) < 0.01
    if obj.shape == "box":
        dyaw = abs((got.pose.yaw - goal.yaw + math.pi / 2) % math.pi - math.pi / 2)
        assert math.degrees(dyaw) < 5.0
