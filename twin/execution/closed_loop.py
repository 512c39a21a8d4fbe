"""The closed loop: look at the table after every pick-and-place and compare it with the plan.

After each pick-and-place the arm is back at the look pose; the camera captures the table,
perception observes it with the expected scene as the prior, and every object is compared
with where the plan put it. Within tolerance the twin takes the observed scene and the run
goes on. Outside it the remaining steps are re-planned from what is seen, through the same
plan-and-verify pipeline (nothing unverified reaches the arm), or the run stops with a
message naming the object and how far it is off. An object that vanished stops the run.

The loop runs on any ``Arm`` and ``Camera``: the simulated cell (``twin.execution.sim_cell``)
or the real one (the UR5e and the live D435).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Collection
from dataclasses import dataclass, field, replace
from typing import Any

from twin.execution.base import Arm, Camera, Capture, ExecutionResult, LogEntry
from twin.execution.look_labeller import observe_look
from twin.geometry import wrap_angle
from twin.plan import Move
from twin.relations import check
from twin.result import PlanResult, StepResult
from twin.scene import Scene

# An object further than this from where the plan put it is off the plan, metres.
TOLERANCE_M = 0.015
# An elongated object turned further than this is off the plan, degrees.
YAW_TOLERANCE_DEG = 25.0
# How much longer than wide an object must be for its yaw to be compared.
ELONGATED = 1.3
# Re-plans from what is seen before the run stops.
MAX_REPLANS = 3


@dataclass(frozen=True)
class LoopConfig:
    """Thresholds of the comparison with the plan."""

    tolerance_m: float = TOLERANCE_M
    yaw_tolerance_deg: float = YAW_TOLERANCE_DEG
    max_replans: int = MAX_REPLANS


@dataclass(frozen=True, eq=False)
class LoopSetup:
    """What the loop needs besides the arm: the camera, planning, perception."""

    # Captures the table at the look pose.
    camera: Camera
    # Plans and verifies the instruction on a scene (the pipeline of `twin plan`).
    replan: Callable[[Scene], PlanResult]
    # Plans the arm's motion: (scene, plan_result, start_q) -> MotionPlan ending at look.
    plan_motion: Callable[..., Any]
    # Observes a capture with a prior: (capture, prior) -> twin.perception Observation.
    observe: Callable[[Capture, Scene], Any] | None = None
    # Thresholds.
    config: LoopConfig = field(default_factory=LoopConfig)
    # Called after each look (e.g. to draw the observed objects and the plan's ghosts).
    on_look: Callable[[Look], None] | None = None


@dataclass(frozen=True)
class Deviation:
    """How far one object is from where the plan expected it."""

    object_id: str
    # Distance between the expected and the observed centre, metres (inf: vanished).
    distance_m: float
    # Yaw difference, degrees (0 for objects whose yaw is not compared).
    yaw_deg: float = 0.0
    # The support expected and the one seen.
    expected_on: str | None = None
    observed_on: str | None = None
    # Not seen at all.
    vanished: bool = False
    # Seen but not in the plan (a new object on the table).
    new: bool = False
    # Vanished: where the plan put it, (x, y) in T, metres.
    expected_xy: tuple[float, float] | None = None

    def to_json(self) -> dict[str, Any]:
        return {
            "id": self.object_id,
            "distance_m": None if self.vanished else round(self.distance_m, 4),
            "yaw_deg": round(self.yaw_deg, 1),
            "expected_on": self.expected_on,
            "observed_on": self.observed_on,
            "vanished": self.vanished,
            "new": self.new,
            "expected_xy": None
            if self.expected_xy is None
            else [round(v, 4) for v in self.expected_xy],
        }

    def describe(self) -> str:
        if self.vanished:
            at = ""
            if self.expected_xy is not None:
                at = f", at ({self.expected_xy[0]:+.3f}, {self.expected_xy[1]:+.3f})"
                at += f" on {self.expected_on}" if self.expected_on else ""
            return f"{self.object_id} vanished (not seen where the plan put it{at})"
        if self.new:
            return f"{self.object_id} is new on the table"
        text = f"{self.object_id} is {self.distance_m * 100:.1f} cm from where the plan put it"
        if self.yaw_deg >= 5.0:
            text += f", turned {self.yaw_deg:.0f} deg"
        if self.expected_on != self.observed_on:
            text += f" (expected on {self.expected_on or 'the table'}, seen on "
            text += f"{self.observed_on or 'the table'})"
        return text


def compare(
    expected: Scene, observed: Scene, config: LoopConfig, *, not_seen: Collection[str] = ()
) -> list[Deviation]:
    """Every object whose observed state is off the expected one, worst first.

    not_seen: ids perception did not see but kept in observed at the expected pose
    (Observation.missing): they vanished all the same.
    """
    out: list[Deviation] = []
    for obj in expected.objects:
        if not observed.has(obj.id) or obj.id in not_seen:
            xy = (obj.pose.x, obj.pose.y)
            out.append(
                Deviation(obj.id, math.inf, vanished=True, expected_on=obj.on, expected_xy=xy)
            )
            continue
        seen = observed.get(obj.id)
        d = math.hypot(seen.pose.x - obj.pose.x, seen.pose.y - obj.pose.y)
        yaw = 0.0
        if max(obj.size[:2]) > ELONGATED * min(obj.size[:2]):
            # A footprint looks the same turned by half a turn.
            yaw = abs(math.degrees(wrap_angle(2 * (seen.pose.yaw - obj.pose.yaw)))) / 2
        off = d > config.tolerance_m or yaw > config.yaw_tolerance_deg or seen.on != obj.on
        if off:
            out.append(Deviation(obj.id, d, yaw, obj.on, seen.on))
    for obj in observed.objects:
        if not expected.has(obj.id):
            out.append(Deviation(obj.id, 0.0, new=True, observed_on=obj.on))
    return sorted(out, key=lambda v: (not v.vanished, -v.distance_m))


@dataclass(frozen=True, eq=False)
class Look:
    """One look at the table after a pick-and-place."""

    # 0-based index of the pick-and-place it followed (over the whole run).
    pick: int
    # The object just moved.
    object_id: str
    # The scene the plan expected, and the one seen.
    expected: Scene
    observed: Scene
    # Objects off the plan (empty: within tolerance).
    deviations: tuple[Deviation, ...]
    # Wall time of capture, perception and comparison, seconds.
    seconds: float
    # What the loop did: "continue", "replan" or "stop".
    action: str = "continue"
    # CPU time of this process over the same step (on a shared machine the wall time
    # also counts waiting for a core), seconds.
    cpu_seconds: float = 0.0
    # The grasps the execution before this look reported slipping (twin.execution.base.Slip).
    slips: tuple = ()

    def to_json(self) -> dict[str, Any]:
        return {
            "pick": self.pick,
            "moved": self.object_id,
            "deviations": [d.to_json() for d in self.deviations],
            "slips": [s.to_json() for s in self.slips],
            "seconds": round(self.seconds, 3),
            "cpu_seconds": round(self.cpu_seconds, 3),
            "action": self.action,
        }


@dataclass(frozen=True, eq=False)
class LoopResult:
    """The outcome of a closed-loop run."""

    # "done" (every step ran and the table as seen satisfies the instruction) or "stopped".
    status: str
    # Why it stopped (names the object and how far it is off), else None.
    reason: str | None
    # The table as last seen.
    observed: Scene
    # The final state of the plan that was carried out last.
    planned: Scene
    # The plan carried out last (the original, or the last re-plan).
    plan_result: PlanResult
    # Every look, in order.
    looks: tuple[Look, ...]
    # Every execution, in order.
    executions: tuple[ExecutionResult, ...]
    # Re-plans made.
    replans: int = 0
    # Whether the table as seen satisfies the instruction's relations.
    satisfied: bool = False

    @property
    def picks_done(self) -> int:
        return len(self.executions)

    def execution(self) -> ExecutionResult:
        """The executions as one ExecutionResult whose final scene is the table as seen."""
        log, offset = [], 0.0
        for i, e in enumerate(self.executions):
            log.extend(LogEntry(offset + x.t, x.event) for x in e.log)
            offset += e.simulated_s
            if i < len(self.looks):
                log.append(LogEntry(offset, f"look {i + 1}: {self.looks[i].action}"))
        runs = self.executions
        return ExecutionResult(
            final=self.observed,
            collision_free=all(e.collision_free for e in runs),
            min_clearance_m=min((e.min_clearance_m for e in runs), default=math.inf),
            planning_s=sum(e.planning_s for e in runs),
            simulated_s=sum(e.simulated_s for e in runs),
            wall_s=sum(e.wall_s for e in runs) + sum(v.seconds for v in self.looks),
            log=tuple(log),
            completed=self.status == "done" and all(e.completed for e in runs),
            contacts=tuple(c for e in runs for c in e.contacts),
            slips=tuple(s for e in runs for s in e.slips),
        )

    def difference(self) -> list[Deviation]:
        """The observed final state against the planned one."""
        return compare(self.planned, self.observed, LoopConfig(tolerance_m=0.0))

    def to_json(self) -> dict[str, Any]:
        """The closed loop's part of `executed` in `twin run --json`."""
        return {
            "loop": self.status,
            "reason": self.reason,
            "satisfied": self.satisfied,
            "observed": self.observed.to_state(),
            "planned": self.planned.to_state(),
            "difference": [d.to_json() for d in self.difference()],
            "replans": self.replans,
            "looks": [look.to_json() for look in self.looks],
        }


def final_relations(plan_result: PlanResult) -> list:
    """The instruction's relations that hold in the plan's final state (what must be seen).

    A relation of an earlier clause that a later clause undoes is not asked of the end.
    """
    final = plan_result.final_state
    relations = list(dict.fromkeys(r for s in plan_result.steps for r in s.relations))
    return [r for r in relations if final is not None and check(final, r).ok]


def relations_hold(scene: Scene, relations) -> bool:
    """Whether every relation holds in scene (an object it names that is gone fails it)."""
    return all(check(scene, r).ok for r in relations)


def _moves(plan_result: PlanResult) -> list[tuple[StepResult, Move]]:
    out = []
    for step in plan_result.steps:
        moves = getattr(step, "executed_moves", step.moves)
        out.extend((step, m) for m in moves)
    return out


def _single_move(plan_result: PlanResult, step: StepResult, move: Move, scene: Scene):
    """A one-move plan from scene (so its motion ends back at the look pose)."""
    after = scene.replaced(scene.get(move.id).moved(move.pose, on=move.on))
    one = StepResult(step.instruction, (move,), after, relations=step.relations)
    return replace(plan_result, steps=(one,), initial=scene, extra={}), after


def look(setup: LoopSetup, expected: Scene, *, pick: int, object_id: str) -> Look:
    """Capture, observe with the expected scene as the prior, compare with it."""
    t0, c0 = time.perf_counter(), time.process_time()
    capture = setup.camera.capture()
    observe = observe_look if setup.observe is None else setup.observe
    observation = observe(capture, expected)
    observed = observation.scene
    # What was not seen stays in the observed scene where it was expected, flagged.
    not_seen = getattr(observation, "missing", ())
    deviations = compare(expected, observed, setup.config, not_seen=not_seen)
    return Look(
        pick,
        object_id,
        expected,
        observed,
        tuple(deviations),
        time.perf_counter() - t0,
        cpu_seconds=time.process_time() - c0,
    )


def run_closed_loop(
    plan_result: PlanResult, *, arm: Arm, setup: LoopSetup, first=None
) -> LoopResult:
    """Carry out a verified plan one pick-and-place at a time, looking after each.

    Args:
        plan_result: The verified (ok) plan; its ``initial`` is the scene as last seen.
        arm: Runs each pick-and-place (its motion ends at the look pose).
        setup: Camera, planning, perception and thresholds.
        first: The motion plan of the whole plan, when already planned (used as it is
            when the plan is a single pick-and-place).

    Raises:
        ExecutionError: an execution fault (the arm stops; nothing further is sent).
        PlanningError: a pick-and-place's motion cannot be planned.
    """
    config = setup.config
    relations = final_relations(plan_result)
    believed = plan_result.initial
    current = plan_result
    queue = _moves(plan_result)
    looks: list[Look] = []
    executions: list[ExecutionResult] = []
    replans = 0
    replanned = False

    def result(status: str, reason: str | None, seen: Scene) -> LoopResult:
        planned = current.final_state or seen
        return LoopResult(
            status=status,
            reason=reason,
            observed=seen,
            planned=planned,
            plan_result=current,
            looks=tuple(looks),
            executions=tuple(executions),
            replans=replans,
            satisfied=status == "done" and relations_hold(seen, relations),
        )

    while True:
        while queue:
            step, move = queue.pop(0)
            one, expected = _single_move(current, step, move, believed)
            if first is not None and len(first.picks) == 1 and not executions:
                motion = first
            else:
                motion = setup.plan_motion(believed, one, start_q=arm.q())
            executions.append(arm.execute(motion, scene=believed, replanned=replanned))
            replanned = False
            seen = look(setup, expected, pick=len(executions) - 1, object_id=move.id)
            seen = replace(seen, slips=executions[-1].slips)
            action, reason = _decide(seen, replans, config)
            looks.append(replace(seen, action=action))
            if setup.on_look is not None:
                setup.on_look(looks[-1])
            if action == "stop":
                return result("stopped", reason, seen.observed)
            believed = seen.observed
            if action == "replan":
                replans += 1
                new = setup.replan(believed)
                if not new.ok:
                    why = seen.deviations[0].describe()
                    return result(
                        "stopped",
                        f"{why}; re-planning from what is seen was {new.status}: {new.reason}",
                        believed,
                    )
                current, queue, replanned = new, _moves(new), True
                # The re-plan may meet the instruction another way (the other potato on
                # the left): the table must then satisfy the re-plan's relations.
                relations = final_relations(new)
        if relations_hold(believed, relations) or replans >= config.max_replans:
            break
        # Every step ran but the table as seen does not satisfy the instruction.
        replans += 1
        new = setup.replan(believed)
        if not new.ok or not _moves(new):
            return result(
                "stopped",
                "the table as seen does not satisfy the instruction and re-planning was "
                f"{new.status}: {new.reason or 'nothing left to move'}",
                believed,
            )
        current, queue, replanned = new, _moves(new), True
        relations = final_relations(new)
    if not relations_hold(believed, relations):
        return result(
            "stopped",
            f"the table as seen does not satisfy the instruction after {replans} re-plan(s)",
            believed,
        )
    return result("done", None, believed)


def _decide(seen: Look, replans: int, config: LoopConfig) -> tuple[str, str | None]:
    # A grasp that slipped but left its object within tolerance needs nothing more; one that
    # left it off the plan is said first in the reason.
    if not seen.deviations:
        return "continue", None
    worst = seen.deviations[0]
    why = worst.describe()
    slipped = [s for s in seen.slips if any(d.object_id == s.object_id for d in seen.deviations)]
    if slipped:
        why = f"{slipped[0].describe()}: {why}"
    if worst.vanished:
        return "stop", f"{why}: stopping; nothing further was moved"
    if replans >= config.max_replans:
        return "stop", f"{why} after {replans} re-plan(s): stopping"
    return "replan", None
