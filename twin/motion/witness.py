"""A second opinion on a grasp refusal: what the station's own plant finds in contact.

A ``GraspFailure`` from ``twin.motion.choice`` names what motion's collision checker
found. ``obstacles_at`` rebuilds that configuration on the station (its own plant and
SceneGraph, the carried object as its real free body moved into the fingers) and lists
what the robot, or the object it carries, is within the checker's padding of. Benchmarks
use it to confirm that a refusal names the real obstacle.
"""

from __future__ import annotations

from twin.motion.choice import GraspFailure
from twin.motion.model import ENV_PADDING_M
from twin.objects import set_object_poses
from twin.scene import Pose2, Scene

# Keyframes at which the fingers straddle the object (the checker ignores it there).
_STRADDLED = ("grasp", "release", "retreat")


def _name(station, body) -> str:
    instance = body.model_instance()
    if instance == station.table:
        return "table"
    if instance == station.arm:
        return f"arm:{body.name()}"
    if instance == station.gripper:
        return f"gripper:{body.name()}"
    if instance == station.camera:
        return "camera"
    return body.name()  # an object: its body is named by its id


def obstacles_at(
    station,
    scene: Scene,
    failure: GraspFailure,
    *,
    goal: Pose2,
    on: str | None,
    padding_m: float = ENV_PADDING_M,
) -> set[str]:
    """What the station finds the robot (or the carried object) within padding of, in
    the configuration of a collision failure.

    Args:
        station: A station of the scene's objects.
        scene: The scene before the move.
        failure: A "collision" GraspFailure (its q, opening, grasp, keyframe).
        goal: The move's goal pose (for a failure at the retreat).
        on: The move's support (None: the table).
        padding_m: Robot-environment distance that counts as contact.

    Returns:
        Obstacle names as ``GraspFailure.obstacle`` spells them.
    """
    obj = scene.get(failure.object_id)
    context = station.create_default_context()
    plant_context = station.plant_context(context)
    where = scene
    if failure.keyframe == "retreat":
        where = scene.replaced(obj.moved(goal, on=on))
    set_object_poses(station.plant, plant_context, station.objects, where)
    station.set_arm_q(plant_context, failure.q)
    station.set_gripper_opening(plant_context, failure.opening_m)
    if failure.carried:
        X_TG = station.tcp_frame.CalcPoseInWorld(plant_context)
        station.plant.SetFreeBodyPose(
            plant_context, station.object_body(obj.id), X_TG @ failure.grasp.X_OG.inverse()
        )
    # What the robot may touch in this configuration: the object it straddles or holds,
    # and (for the housing, while the held object touches it) the surface it rests on.
    resting = None
    if failure.carried and failure.keyframe in ("lift", "place"):
        resting = (obj.on if failure.keyframe == "lift" else on) or "table"
    query = station.scene_graph.get_query_output_port().Eval(
        station.scene_graph.GetMyContextFromRoot(context)
    )
    inspector = query.inspector()
    robot = {station.arm, station.gripper, station.camera}
    found: set[str] = set()
    for pair in query.ComputeSignedDistancePairwiseClosestPoints(padding_m):
        a, b = (
            station.plant.GetBodyFromFrameId(inspector.GetFrameId(g))
            for g in (pair.id_A, pair.id_B)
        )
        for mine, other in ((a, b), (b, a)):
            mine_name, other_name = _name(station, mine), _name(station, other)
            carried = failure.carried and mine_name == obj.id
            if mine.model_instance() not in robot and not carried:
                continue
            if carried and other.model_instance() in robot:
                continue  # the object held
            if other_name == obj.id and (failure.carried or failure.keyframe in _STRADDLED):
                continue  # the object straddled (or held)
            self_pair = other.model_instance() in robot
            if self_pair and pair.distance > 0.0:
                continue  # the robot's own parts have no padding
            housing = mine_name == "gripper:rg2_base_link"
            if resting is not None and other_name == resting and (housing or carried):
                continue
            found.add(other_name)
    return found
