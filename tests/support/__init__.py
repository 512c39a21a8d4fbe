"""Shared test helpers: the repository's paths, an object factory, plans built by hand and
plans made by the offline planner."""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from pathlib import Path

from twin.plan import Move
from twin.relations import Relation
from twin.result import PlanResult, StepResult
from twin.scene import ObjectState, Pose2, Scene

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples" / "scenes"
PAPER = ROOT / "benchmarks" / "paper"
DATA = ROOT / "tests" / "data"


def obj(
    oid: str,
    shape: str = "box",
    size: Sequence[float] = (0.05, 0.05, 0.05),
    x: float = 0.0,
    y: float = 0.0,
    yaw_deg: float = 0.0,
    *,
    label: str | None = None,
    **kw,
) -> ObjectState:
    """An object labelled by its id (unless label says otherwise), at (x, y, yaw in degrees)."""
    return ObjectState(
        oid, label or oid, shape, tuple(size), Pose2(x, y, math.radians(yaw_deg)), **kw
    )


def box(
    oid: str,
    x: float = 0.0,
    y: float = 0.0,
    size: Sequence[float] = (0.05, 0.05, 0.05),
    yaw_deg: float = 0.0,
    *,
    shape: str = "box",
    **kw,
) -> ObjectState:
    """A 5 cm block (by default) at (x, y)."""
    return obj(oid, shape, size, x, y, yaw_deg, **kw)


def moves_plan(
    scene: Scene,
    moves: Iterable[tuple[str, Pose2, str | None]],
    *,
    step_per_move: bool = False,
    relations: Sequence[Relation] | None = None,
    instruction: str = "move",
) -> PlanResult:
    """An ok plan of (id, goal pose, support) moves: one step of them all, or one step per
    move (with one relation each when relations are given)."""
    moves = list(moves)
    if not step_per_move:
        after = scene
        for oid, pose, on in moves:
            after = after.replaced(after.get(oid).moved(pose, on=on))
        step = StepResult(instruction, tuple(Move(oid, p, on) for oid, p, on in moves), after)
        return PlanResult(instruction, "ok", None, steps=(step,), initial=scene)
    steps, state = [], scene
    rels = list(relations) if relations is not None else [None] * len(moves)
    for (oid, pose, on), rel in zip(moves, rels, strict=True):
        state = state.replaced(state.get(oid).moved(pose, on=on))
        extra = {"relations": (rel,)} if rel is not None else {}
        steps.append(StepResult(f"move {oid}", (Move(oid, pose, on),), state, **extra))
    return PlanResult(instruction, "ok", None, steps=tuple(steps), initial=scene)


def offline_plan(scene: Scene, text: str, *, planner=None, retriever=None, make_room=True):
    """The offline pipeline's plan of an instruction (relation checks only, no Drake)."""
    from twin.pipeline import plan_instruction
    from twin.reasoning.instruction import parse_instruction
    from twin.reasoning.offline import OfflinePlanner

    return plan_instruction(
        scene,
        text,
        planner=planner or OfflinePlanner(),
        parse=parse_instruction,
        retriever=retriever,
        make_room=make_room,
    )
