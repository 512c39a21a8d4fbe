"""Grasping what people put on tables: generated kitchen, desk and workshop objects.

Each seed draws one case: an object of a kitchen, desk or workshop family (heights
1-120 mm, widths 10-160 mm: flat ones, and some no grasp can hold; a round one lies on
its flattest side), in one situation:

- ``alone``: on the table, moved to a free spot;
- ``neighbour``: a box stands 2-3 cm beside it (on a random side), moved to a free spot;
- ``support``: a plate or tray lies 2-3 cm beside it, moved to a free spot;
- ``onto``: moved onto a plate or tray.

Every case is planned with the twin's motion planner (grasp candidates, IK, Drake's
collision checker, paths); a planned one is executed in the Drake simulation
(``SimExecutor``) and its final pose read back from the plant. A refusal that blames a
collision is checked on the station's own plant (``twin.motion.witness``): does its
named obstacle really touch the robot in that configuration?

Figures per class: planning success among the objects that fit the stroke and stand
>= 5 mm tall ("fit"), executed within 1 cm / 5 deg and without robot contact, refusals
whose named obstacle is the real one, and the planning time per pick-and-place.
Targets: >= 99 % of fitting objects planned and executed; 100 % of collision refusals
name the real obstacle; median planning <= 1 s.

Seeds 0-99 are the development range (tuning), 1000-1099 the held-out range;
``--tight`` draws crowded cases instead (tall boxes 5-15 mm beside the object or the
goal), where most refusals happen, to measure how they name their obstacle:

    .venv/bin/python benchmarks/grasp.py --seeds 0:100
    .venv/bin/python benchmarks/grasp.py --seeds 1000:1100
    .venv/bin/python benchmarks/grasp.py --tight --seeds 2000:2060
"""

from __future__ import annotations

import argparse
import json
import logging
import math
import os
import statistics
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ.setdefault("DRAKE_ALLOW_NETWORK", "none")

from twin.errors import PlanningError  # noqa: E402
from twin.geometry import polygon_gap  # noqa: E402
from twin.motion.grasp import MIN_GRASP_HEIGHT_M, fit_problem  # noqa: E402
from twin.plan import Move  # noqa: E402
from twin.result import PlanResult, StepResult  # noqa: E402
from twin.scene import ObjectState, Pose2, Scene, Workspace  # noqa: E402

# name, shape, length range, width range (None: round, = length), height range (metres).
FAMILIES = {
    "kitchen": [
        ("knife", "box", (0.17, 0.23), (0.015, 0.025), (0.008, 0.015)),
        ("fork", "box", (0.17, 0.21), (0.02, 0.03), (0.010, 0.020)),
        ("cup", "cylinder", (0.07, 0.09), None, (0.08, 0.11)),
        ("bottle", "cylinder", (0.06, 0.08), None, (0.10, 0.12)),
        ("apple", "ellipsoid", (0.06, 0.09), (0.06, 0.09), (0.06, 0.09)),
        ("carrot", "ellipsoid", (0.15, 0.22), (0.025, 0.04), (0.025, 0.04)),
        ("sponge", "box", (0.08, 0.11), (0.05, 0.07), (0.02, 0.04)),
        ("oval_dish", "cylinder", (0.12, 0.16), (0.07, 0.10), (0.02, 0.04)),
        ("coaster", "cylinder", (0.09, 0.10), None, (0.005, 0.008)),
        ("napkin", "box", (0.12, 0.16), (0.10, 0.14), (0.002, 0.004)),
    ],
    "desk": [
        ("phone", "box", (0.14, 0.16), (0.065, 0.078), (0.007, 0.010)),
        ("pen", "box", (0.13, 0.15), (0.010, 0.014), (0.010, 0.014)),
        ("stapler", "box", (0.13, 0.17), (0.035, 0.045), (0.04, 0.06)),
        ("mouse", "ellipsoid", (0.10, 0.12), (0.055, 0.065), (0.03, 0.04)),
        ("mug", "cylinder", (0.08, 0.09), None, (0.09, 0.10)),
        ("eraser", "box", (0.04, 0.06), (0.015, 0.025), (0.008, 0.012)),
        ("usb_stick", "box", (0.04, 0.06), (0.012, 0.02), (0.005, 0.009)),
        ("sticky_notes", "box", (0.07, 0.08), (0.07, 0.08), (0.010, 0.020)),
        ("notebook", "box", (0.20, 0.22), (0.14, 0.16), (0.008, 0.015)),
        ("card", "box", (0.085, 0.086), (0.054, 0.055), (0.001, 0.003)),
    ],
    "workshop": [
        ("wrench", "box", (0.15, 0.20), (0.02, 0.035), (0.006, 0.010)),
        ("screwdriver", "ellipsoid", (0.18, 0.22), (0.025, 0.035), (0.025, 0.035)),
        ("tape", "cylinder", (0.06, 0.08), None, (0.035, 0.045)),
        ("block", "box", (0.08, 0.12), (0.04, 0.10), (0.03, 0.06)),
        ("spray_can", "cylinder", (0.06, 0.07), None, (0.11, 0.12)),
        ("pliers", "box", (0.16, 0.20), (0.04, 0.06), (0.012, 0.020)),
        ("nut", "cylinder", (0.015, 0.03), None, (0.008, 0.015)),
        ("offcut", "box", (0.10, 0.14), (0.09, 0.105), (0.015, 0.03)),
        ("sheet", "box", (0.12, 0.20), (0.08, 0.15), (0.001, 0.004)),
        ("crate", "box", (0.12, 0.16), (0.12, 0.16), (0.06, 0.10)),
    ],
}
SITUATIONS = ("alone", "neighbour", "support", "onto")
# Crowded on purpose (``--tight``), to measure how refusals name their obstacle: tall boxes
# 5-15 mm either side of the object at the pick, or one 5-15 mm beside the goal.
TIGHT = ("tight_pick", "tight_place")
# Where objects are drawn (inside the arm's comfortable reach), metres.
_X, _Y = (-0.26, 0.26), (-0.19, 0.16)
# A goal is at least this far from everything else.
_GOAL_GAP_M = 0.04
# Executed within these of the goal.
POSITION_TOLERANCE_M, YAW_TOLERANCE_DEG = 0.01, 5.0


@dataclass(frozen=True)
class Case:
    seed: int
    domain: str
    family: str
    situation: str
    scene: Scene
    object_id: str
    goal: Pose2
    on: str | None


@dataclass
class Outcome:
    case: Case
    fits: bool
    planned: bool = False
    planning_s: float | None = None
    executed: bool | None = None
    position_error_m: float | None = None
    yaw_error_deg: float | None = None
    refusal: dict | None = None
    # For a collision refusal: whether the station confirms its named obstacle.
    obstacle_confirmed: bool | None = None
    # Executed: whether the simulation reported the object slipping in the grip, and
    # whether it ended off its goal (over 1 cm / 5 deg, or not on its support).
    slip_reported: bool | None = None
    off_goal: bool | None = None
    notes: list[str] = field(default_factory=list)


def _draw_object(rng, domain: str) -> tuple[str, ObjectState]:
    name, shape, lr, wr, hr = FAMILIES[domain][rng.integers(len(FAMILIES[domain]))]
    length = float(rng.uniform(*lr))
    width = length if wr is None else float(rng.uniform(*wr))
    if shape == "cylinder" and wr is not None and abs(length - width) < 0.01:
        width = length - 0.01  # an elliptic one stays elliptic
    height = float(rng.uniform(*hr))
    if shape == "ellipsoid":
        # A fruit or a tool lies on its flattest side (taller than wide it would roll).
        height = min(height, 0.95 * min(length, width))
    return name, ObjectState(name, name, shape, (length, width, height), Pose2(0.0, 0.0))


def _inside(obj: ObjectState, ws: Workspace) -> bool:
    fp = obj.footprint()
    return bool((abs(fp[:, 0]) <= ws.size_x / 2 - 0.01).all()) and bool(
        (abs(fp[:, 1]) <= ws.size_y / 2 - 0.01).all()
    )


def _free(obj: ObjectState, others, ws, gap: float) -> bool:
    return _inside(obj, ws) and all(
        polygon_gap(obj.footprint(), o.footprint()) >= gap for o in others
    )


def _random_pose(rng) -> Pose2:
    return Pose2(
        float(rng.uniform(*_X)), float(rng.uniform(*_Y)), float(rng.uniform(-math.pi, math.pi))
    )


def _support(rng) -> ObjectState:
    if rng.random() < 0.5:
        d = float(rng.uniform(0.20, 0.26))
        return ObjectState(
            "plate",
            "plate",
            "cylinder",
            (d, d, float(rng.uniform(0.015, 0.025))),
            Pose2(0, 0),
            support=True,
        )
    size = (
        float(rng.uniform(0.24, 0.30)),
        float(rng.uniform(0.17, 0.22)),
        float(rng.uniform(0.015, 0.025)),
    )
    return ObjectState("tray", "tray", "box", size, Pose2(0, 0), support=True)


def _beside(rng, obj: ObjectState, other: ObjectState, gap: float) -> ObjectState:
    # `other` turned like obj, its footprint `gap` from obj's along one of obj's axes.
    axis = int(rng.integers(2))
    sign = 1.0 if rng.random() < 0.5 else -1.0
    d = obj.size[axis] / 2 + gap + other.size[axis] / 2
    c, s = math.cos(obj.pose.yaw), math.sin(obj.pose.yaw)
    u = np.array([c, s]) if axis == 0 else np.array([-s, c])
    p = np.array([obj.pose.x, obj.pose.y]) + sign * d * u
    return other.moved(Pose2(float(p[0]), float(p[1]), obj.pose.yaw))


def _tall_box(rng, name: str) -> ObjectState:
    size = (float(rng.uniform(0.04, 0.08)), float(rng.uniform(0.04, 0.08)))
    return ObjectState(name, "box", "box", (*size, float(rng.uniform(0.06, 0.12))), Pose2(0, 0))


def make_case(seed: int, *, tight: bool = False, tries: int = 400) -> Case | None:
    """The case of one seed (None when no valid layout was drawn)."""
    rng = np.random.default_rng(seed)
    domain = ("kitchen", "desk", "workshop")[seed % 3]
    situation = TIGHT[(seed // 3) % 2] if tight else SITUATIONS[(seed // 3) % 4]
    ws = Workspace(0.70, 0.50)
    family, proto = _draw_object(rng, domain)
    for _ in range(tries):
        obj = proto.moved(_random_pose(rng))
        if not _inside(obj, ws):
            continue
        others: list[ObjectState] = []
        if situation == "neighbour":
            box = ObjectState(
                "neighbour",
                "box",
                "box",
                (
                    float(rng.uniform(0.04, 0.08)),
                    float(rng.uniform(0.04, 0.08)),
                    float(rng.uniform(0.04, 0.12)),
                ),
                Pose2(0, 0),
            )
            others.append(_beside(rng, obj, box, float(rng.uniform(0.02, 0.03))))
        elif situation == "support":
            others.append(_beside(rng, obj, _support(rng), float(rng.uniform(0.02, 0.03))))
        elif situation == "tight_pick":
            gap = float(rng.uniform(0.005, 0.015))
            first = _beside(rng, obj, _tall_box(rng, "left"), gap)
            # The second on the opposite side of the first.
            d = np.array([first.pose.x - obj.pose.x, first.pose.y - obj.pose.y])
            far = _tall_box(rng, "right")
            u = d / np.linalg.norm(d)
            axis_extent = abs(float(u @ [math.cos(obj.pose.yaw), math.sin(obj.pose.yaw)]))
            half = obj.size[0] / 2 if axis_extent > 0.5 else obj.size[1] / 2
            half_far = far.size[0] / 2 if axis_extent > 0.5 else far.size[1] / 2
            p = np.array([obj.pose.x, obj.pose.y]) - u * (half + gap + half_far)
            others += [first, far.moved(Pose2(float(p[0]), float(p[1]), obj.pose.yaw))]
        elif situation == "tight_place":
            others.append(_tall_box(rng, "tower").moved(_random_pose(rng)))
        elif situation == "onto":
            sup = _support(rng).moved(_random_pose(rng))
            if not _free(sup, [obj], ws, _GOAL_GAP_M):
                continue
            others.append(sup)
        least = 0.004 if situation == "tight_pick" else 0.019
        if not all(_free(o, [obj], ws, least) for o in others):
            continue
        if len(others) == 2 and polygon_gap(others[0].footprint(), others[1].footprint()) <= 0:
            continue
        on = None
        if situation == "onto":
            sup = others[0]
            goal = Pose2(sup.pose.x, sup.pose.y, float(rng.uniform(-math.pi, math.pi)))
            placed = obj.moved(goal)
            if polygon_gap(placed.footprint(), obj.footprint()) < _GOAL_GAP_M:
                continue
            if max(obj.size[:2]) > 1.2 * max(sup.size[:2]) or min(obj.size[:2]) > min(sup.size[:2]):
                continue
            on = sup.id
        elif situation == "tight_place":
            tower = others[0]
            goal = _beside(rng, tower, obj, float(rng.uniform(0.005, 0.015))).pose
            placed = obj.moved(goal)
            if not _free(placed, [obj], ws, _GOAL_GAP_M) or not _free(placed, [tower], ws, 0.004):
                continue
        else:
            goal = _random_pose(rng)
            if not _free(obj.moved(goal), [obj, *others], ws, _GOAL_GAP_M):
                continue
        scene = Scene(f"grasp_{seed}", ws, (obj, *others))
        return Case(seed, domain, family, situation, scene, obj.id, goal, on)
    return None


def _plan_result(case: Case) -> PlanResult:
    scene = case.scene
    after = scene.replaced(scene.get(case.object_id).moved(case.goal, on=case.on))
    step = StepResult("move", (Move(case.object_id, case.goal, case.on),), after)
    return PlanResult("move", "ok", None, steps=(step,), initial=scene)


def _yaw_error_deg(obj: ObjectState, got: float, want: float) -> float:
    period = math.pi  # boxes, ellipsoids and (elliptic) cylinders look the same turned 180 deg
    if obj.shape == "cylinder" and abs(obj.size[0] - obj.size[1]) < 1e-3 * obj.size[0]:
        return 0.0
    d = (got - want + period / 2) % period - period / 2
    return abs(math.degrees(d))


def run_case(case: Case, *, execute: bool = True) -> Outcome:
    """Plan (and execute) one case."""
    from twin.execution.sim import SimExecutor
    from twin.motion.model import CollisionModel
    from twin.motion.planner import plan_motion
    from twin.motion.witness import obstacles_at
    from twin.station import build_station

    obj = case.scene.get(case.object_id)
    fits = fit_problem(obj) is None and obj.height >= MIN_GRASP_HEIGHT_M
    out = Outcome(case, fits)
    station = build_station(case.scene)
    model = CollisionModel(station)
    t0 = time.perf_counter()
    try:
        motion = plan_motion(station, _plan_result(case), model=model)
    except PlanningError as e:
        out.planning_s = time.perf_counter() - t0
        failure = getattr(e, "failure", None)
        out.refusal = {"message": str(e)}
        if failure is not None:
            out.refusal.update(
                reason=failure.reason, phase=failure.phase, obstacle=failure.obstacle
            )
            if failure.reason == "collision":
                seen = obstacles_at(station, case.scene, failure, goal=case.goal, on=case.on)
                out.obstacle_confirmed = failure.obstacle in seen
                out.refusal["station_sees"] = sorted(seen)
        else:
            out.refusal["reason"] = "path"
        return out
    out.planned = True
    out.planning_s = time.perf_counter() - t0
    if not execute:
        return out
    result = SimExecutor().execute(motion, scene=case.scene)
    got = result.final.get(case.object_id)
    out.position_error_m = math.hypot(got.pose.x - case.goal.x, got.pose.y - case.goal.y)
    out.yaw_error_deg = _yaw_error_deg(obj, got.pose.yaw, case.goal.yaw)
    out.off_goal = not (
        out.position_error_m <= POSITION_TOLERANCE_M
        and out.yaw_error_deg <= YAW_TOLERANCE_DEG
        and got.on == case.on
    )
    out.slip_reported = any(s.object_id == case.object_id for s in result.slips)
    out.executed = result.completed and result.collision_free and not out.off_goal
    if out.slip_reported:
        out.notes.append(
            "slips: "
            + "; ".join(
                f"{s.drift_m * 1000:.0f} mm, {s.turn_deg:.0f} deg at t={s.t:.2f} s"
                for s in result.slips
            )
        )
    if not result.collision_free:
        out.notes.append("contacts: " + "; ".join(result.contacts))
    if got.on != case.on:
        out.notes.append(f"ended on {got.on}, not {case.on}")
    return out


def _run_seed(work: tuple[int, bool, bool]) -> tuple[int, Outcome | None, float]:
    """(seed, its outcome or None when no layout was drawn, CPU seconds): one case, in
    whichever process runs it."""
    seed, tight, execute = work
    logging.getLogger("drake").setLevel(logging.WARNING)
    cpu0 = time.process_time()
    case = make_case(seed, tight=tight)
    o = None if case is None else run_case(case, execute=execute)
    return seed, o, time.process_time() - cpu0


def _pct(k: int, n: int) -> str:
    return f"{k}/{n} ({100 * k / n:.0f} %)" if n else "-"


def summary_rows(outcomes: list[Outcome]) -> list[dict]:
    """One row per class (situation, domain, flat objects, all)."""
    groups: dict[str, list[Outcome]] = {}
    for o in outcomes:
        c = o.case
        keys = [f"situation: {c.situation}", f"domain: {c.domain}", "all"]
        if c.scene.get(c.object_id).height < 0.015:
            keys.append("flat (< 15 mm)")
        for k in keys:
            groups.setdefault(k, []).append(o)
    order = (
        [f"situation: {s}" for s in SITUATIONS + TIGHT]
        + [f"domain: {d}" for d in FAMILIES]
        + ["flat (< 15 mm)", "all"]
    )
    rows = []
    for k in order:
        g = groups.get(k, [])
        if not g:
            continue
        fit = [o for o in g if o.fits]
        done = [o for o in fit if o.planned and o.executed]
        planned = [o for o in fit if o.planned]
        refused = [o for o in g if o.refusal is not None and o.refusal.get("reason") == "collision"]
        named = [o for o in refused if o.obstacle_confirmed]
        unfit_refused = [o for o in g if not o.fits and not o.planned]
        # Slips: of the executed objects that ended off their goal, how many the
        # simulation reported slipping (the target: all); and the placed ones it did.
        off = [o for o in g if o.off_goal]
        off_reported = [o for o in off if o.slip_reported]
        placed_reported = [o for o in g if o.off_goal is False and o.slip_reported]
        times = [o.planning_s for o in g if o.planned and o.planning_s is not None]
        rows.append(
            {
                "class": k,
                "cases": len(g),
                "fit": len(fit),
                "planned": _pct(len(planned), len(fit)),
                "executed": _pct(len(done), len(fit)),
                "collision_refusals_named": _pct(len(named), len(refused)),
                "unfit_refused": _pct(len(unfit_refused), len(g) - len(fit)),
                "off_goal_slip_reported": _pct(len(off_reported), len(off)),
                "placed_slip_reported": len(placed_reported),
                "median_plan_s": f"{statistics.median(times):.2f}" if times else "-",
            }
        )
    return rows


def markdown(rows: list[dict]) -> str:
    head = (
        "| class | cases | fit | planned (of fit) | executed <= 1 cm / 5 deg (of fit) | "
        "collision refusals naming the real obstacle | unfit refused | "
        "off goal with a slip reported | placed with a slip reported | median plan s |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n"
    )
    return head + "\n".join(
        f"| {r['class']} | {r['cases']} | {r['fit']} | {r['planned']} | {r['executed']} | "
        f"{r['collision_refusals_named']} | {r['unfit_refused']} | "
        f"{r['off_goal_slip_reported']} | {r['placed_slip_reported']} | {r['median_plan_s']} |"
        for r in rows
    )


def _seeds(spec: str) -> range:
    a, b = spec.split(":")
    return range(int(a), int(b))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--seeds", default="0:24", help="seed range a:b (dev 0:100, held-out 1000:1100)"
    )
    parser.add_argument("--no-sim", action="store_true", help="plan only, do not execute")
    parser.add_argument(
        "--tight", action="store_true", help="crowded cases (neighbours 5-15 mm away) instead"
    )
    parser.add_argument("--out", type=Path, help="write every case's outcome as JSON here")
    parser.add_argument("-v", "--verbose", action="store_true", help="print every case")
    parser.add_argument(
        "--jobs", type=int, default=1, help="cases run at once, in this many processes"
    )
    args = parser.parse_args(argv)
    if args.jobs < 1:
        parser.error(f"--jobs must be at least 1, not {args.jobs}")
    logging.getLogger("drake").setLevel(logging.WARNING)
    outcomes = []
    t0 = time.perf_counter()
    cpu = 0.0
    work = [(seed, args.tight, not args.no_sim) for seed in _seeds(args.seeds)]
    if args.jobs > 1:
        from concurrent.futures import ProcessPoolExecutor

        pool = ProcessPoolExecutor(max_workers=args.jobs)
        done = pool.map(_run_seed, work)
    else:
        pool, done = None, map(_run_seed, work)
    for seed, o, case_cpu in done:
        cpu += case_cpu
        if o is None:
            print(f"seed {seed}: no layout drawn", file=sys.stderr)
            continue
        case = o.case
        outcomes.append(o)
        if (
            args.verbose
            or (o.fits and not (o.planned and o.executed is not False))
            or (o.obstacle_confirmed is False)
        ):
            obj = case.scene.get(case.object_id)
            size = "x".join(f"{v * 1000:.0f}" for v in obj.size)
            status = (
                f"executed={o.executed} err={o.position_error_m and o.position_error_m * 1000:.1f} mm "
                f"{o.yaw_error_deg and o.yaw_error_deg:.1f} deg"
                if o.planned and o.executed is not None
                else ("planned" if o.planned else f"refused: {o.refusal}")
            )
            print(
                f"seed {seed} {case.domain}/{case.situation} {case.family} {obj.shape} {size} mm fits={o.fits}: {status} {o.notes or ''}"
            )
    rows = summary_rows(outcomes)
    print(markdown(rows))
    if pool is not None:
        pool.shutdown()
    print(
        f"({len(outcomes)} cases, seeds {args.seeds}, wall {time.perf_counter() - t0:.0f} s, "
        f"CPU {cpu:.0f} s in {args.jobs} process(es))"
    )
    if args.out:
        args.out.write_text(
            json.dumps(
                {
                    "seeds": args.seeds,
                    "cpu_s": round(cpu, 1),
                    "rows": rows,
                    "cases": [
                        {
                            "seed": o.case.seed,
                            "domain": o.case.domain,
                            "situation": o.case.situation,
                            "family": o.case.family,
                            "size": list(o.case.scene.get(o.case.object_id).size),
                            "fits": o.fits,
                            "planned": o.planned,
                            "planning_s": o.planning_s,
                            "executed": o.executed,
                            "position_error_m": o.position_error_m,
                            "yaw_error_deg": o.yaw_error_deg,
                            "refusal": o.refusal,
                            "obstacle_confirmed": o.obstacle_confirmed,
                            "slip_reported": o.slip_reported,
                            "off_goal": o.off_goal,
                            "notes": o.notes,
                        }
                        for o in outcomes
                    ],
                },
                indent=1,
            )
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
