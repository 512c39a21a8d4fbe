"""Grip cases for tests and benchmarks/grip.py: one object picked and placed in the twin,
planned for what is believed (its nominal mass and friction), simulated on what is true.

A grasp can be forced off the object's centre (``offset_m``): the candidates are limited to
that offset while the motion is planned.
"""

from __future__ import annotations

from contextlib import contextmanager
from dataclasses import dataclass

from twin.execution.base import ExecutionResult
from twin.result import Move, PlanResult, StepResult
from twin.scene import ObjectState, Pose2, Scene, Workspace


@dataclass(frozen=True)
class GripRun:
    """One simulated pick-and-place of a grip case."""

    result: ExecutionResult
    goal: Pose2
    # Final distance from the goal (metres) and yaw error (degrees).
    position_error_m: float
    yaw_error_deg: float
    # The grasp's offset from the centre, metres.
    offset_m: float


def one_move(obj: ObjectState, goal: Pose2) -> tuple[Scene, PlanResult]:
    """A scene holding obj alone and the verified-looking plan that moves it to goal."""
    scene = Scene(name=f"grip_{obj.id}", workspace=Workspace(), objects=(obj,))
    after = scene.replaced(obj.moved(goal))
    step = StepResult("move", (Move(obj.id, goal, None),), after)
    return scene, PlanResult("move", "ok", None, steps=(step,), initial=scene)


@contextmanager
def grasps_at(offset_m: float | None):
    """While planning, only grasp candidates this far off centre (None: every one)."""
    # Imported here for start-up time: it loads pydrake.
    import twin.motion.choice as choice

    original = choice.grasp_candidates
    if offset_m is not None:

        def limited(obj):
            return [g for g in original(obj) if abs(g.offset_m - offset_m) < 1e-4]

        choice.grasp_candidates = limited
    try:
        yield
    finally:
        choice.grasp_candidates = original


def run_grip(
    believed: ObjectState,
    truth: ObjectState,
    goal: Pose2,
    *,
    offset_m: float | None = None,
    cell=None,
) -> GripRun:
    """Plan the move of ``believed`` to goal, simulate it on ``truth`` (same id and pose)."""
    import math

    # Imported here for start-up time: they load pydrake.
    from twin.execution.sim import SimExecutor
    from twin.geometry import wrap_angle
    from twin.motion.planner import plan_motion
    from twin.station import build_station

    scene, plan = one_move(believed, goal)
    with grasps_at(offset_m):
        motion = plan_motion(build_station(scene, cell=cell), plan)
    true_scene = scene.replaced(truth)
    result = SimExecutor(cell).execute(motion, scene=true_scene)
    f = result.final.get(truth.id)
    yaw = abs(math.degrees(wrap_angle(f.pose.yaw - goal.yaw)))
    if truth.shape != "box" and abs(truth.size[0] - truth.size[1]) < 1e-6:
        yaw = 0.0  # a round footprint has no yaw to keep
    else:
        yaw = min(yaw, 180.0 - yaw)  # a footprint turned half a turn is the same
    offset = motion.picks[0].grasp.offset_m
    return GripRun(
        result=result,
        goal=goal,
        position_error_m=math.hypot(f.pose.x - goal.x, f.pose.y - goal.y),
        yaw_error_deg=yaw,
        offset_m=offset,
    )
