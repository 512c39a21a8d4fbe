"""Motion planning and simulated execution on the example scenes, with random placements.

For each scene (and a synthetic one with a 45 cm pillar, which the transfer must go
around with RRT-Connect), N random valid placements (an object that the RG2 can hold, moved to a
free spot of the workspace or onto the plate) are drawn; a placement counts as reachable
when IK solves all its keyframes. For each reachable one the pick-and-place is planned
(IK + paths + timing + fine clearance check) and timed; the first K of them are executed
in the Drake simulation and the final pose is compared with the plan.

Targets: median planning time per pick-and-place <= 2 s on 2 cores, planning success
>= 99 % of reachable placements, executed pose within 1 cm and 5 deg, no arm contact.

    .venv/bin/python benchmarks/motion.py --n 20 --sim 3
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ.setdefault("DRAKE_ALLOW_NETWORK", "none")

from twin.errors import PlanningError  # noqa: E402
from twin.geometry import wrap_angle  # noqa: E402
from twin.motion.grasp import choose_grasp  # noqa: E402
from twin.relations import validity_violations  # noqa: E402
from twin.scene import Pose2, Scene, load_scene  # noqa: E402

SCENES = sorted((ROOT / "examples" / "scenes").glob("*.yaml"))
# A synthetic scene whose 45 cm pillar stands taller than the lift height: moves across
# it need RRT-Connect.
TOWER = "eggplant_and_tower"


def tower_scene() -> Scene:
    from dataclasses import replace

    from twin.scene import ObjectState

    base = load_scene(ROOT / "examples" / "scenes" / "eggplant_and_plate.yaml")
    pillar = ObjectState("pillar", "pillar", "box", (0.06, 0.06, 0.45), Pose2(0.0, -0.17, 0.0))
    return replace(base, name=TOWER, objects=base.objects + (pillar,))


def graspable(scene: Scene) -> list[str]:
    out = []
    for o in scene.objects:
        if o.support or o.height > 0.3:
            continue
        try:
            choose_grasp(o)
        except PlanningError:
            continue
        out.append(o.id)
    return out


def random_placement(scene: Scene, rng: np.random.Generator, *, tries: int = 200):
    """(object id, goal pose, support) of a valid random move, or None."""
    ids = graspable(scene)
    supports = [o for o in scene.objects if o.support]
    for _ in range(tries):
        oid = ids[rng.integers(len(ids))]
        obj = scene.get(oid)
        yaw = float(rng.uniform(-math.pi, math.pi))
        on = None
        if supports and rng.random() < 0.3:
            sup = supports[rng.integers(len(supports))]
            r = 0.3 * min(sup.size[0], sup.size[1])
            pose = Pose2(
                sup.pose.x + float(rng.uniform(-r, r)), sup.pose.y + float(rng.uniform(-r, r)), yaw
            )
            on = sup.id
        else:
            hx, hy = scene.workspace.size_x / 2, scene.workspace.size_y / 2
            pose = Pose2(float(rng.uniform(-hx, hx)), float(rng.uniform(-hy, hy)), yaw)
        after = scene.replaced(obj.moved(pose, on=on))
        if not validity_violations(scene, after, concerned=[oid]):
            return oid, pose, on
    return None


def yaw_error_deg(a: float, b: float) -> float:
    return abs(math.degrees(wrap_angle(a - b)))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=10, help="random placements per scene")
    parser.add_argument("--sim", type=int, default=2, help="of those, executed in simulation")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)

    from twin.execution.sim import SimExecutor
    from twin.motion.choice import keyframes_for
    from twin.motion.model import CollisionModel
    from twin.motion.planner import plan_motion
    from twin.plan import Move
    from twin.result import PlanResult, StepResult
    from twin.station import build_station

    rng = np.random.default_rng(args.seed)
    rows = []
    all_times, all_ok, all_reach, all_err, all_yaw, all_contacts, all_rrt = [], 0, 0, [], [], 0, 0
    for path in [*SCENES, Path(TOWER)]:
        scene = tower_scene() if path.name == TOWER else load_scene(path)
        station = build_station(scene)
        model = CollisionModel(station)
        times, ok, reachable, errs, yaws, contacts, rrt, sims, drawn = [], 0, 0, [], [], 0, 0, 0, 0
        failures = []
        while drawn < args.n:
            placement = random_placement(scene, rng)
            if placement is None:
                break
            drawn += 1
            oid, pose, on = placement
            try:
                keyframes_for(station, scene, scene.get(oid), pose, on=on)
            except PlanningError:
                continue
            reachable += 1
            after = scene.replaced(scene.get(oid).moved(pose, on=on))
            plan = PlanResult(
                "benchmark",
                "ok",
                None,
                steps=(StepResult("benchmark", (Move(oid, pose, on),), after),),
                initial=scene,
            )
            t0 = time.perf_counter()
            try:
                motion = plan_motion(station, plan, model=model)
            except PlanningError as e:
                failures.append(str(e))
                continue
            times.append(time.perf_counter() - t0)
            ok += 1
            rrt += sum(1 for s in motion.picks[0].segments if s.sampled) > 0
            if sims < args.sim:
                sims += 1
                result = SimExecutor(station.cell).execute(motion, scene=scene)
                got, want = result.final.get(oid).pose, pose
                errs.append(math.hypot(got.x - want.x, got.y - want.y))
                yaws.append(yaw_error_deg(got.yaw, want.yaw))
                contacts += 0 if result.collision_free else 1
        rows.append((path.stem, drawn, reachable, ok, times, rrt, errs, yaws, contacts, sims))
        for f in failures[:3]:
            print(f"  {path.stem}: planning failed: {f}")
        all_times += times
        all_ok += ok
        all_reach += reachable
        all_err += errs
        all_yaw += yaws
        all_contacts += contacts
        all_rrt += rrt

    def med(v):
        return f"{np.median(v):.2f}" if v else "-"

    def mx(v, scale=1.0, fmt="{:.1f}"):
        return fmt.format(max(v) * scale) if v else "-"

    header = (
        f"{'scene':22} {'drawn':>5} {'reach':>5} {'planned':>7} {'med s':>6} {'p90 s':>6} "
        f"{'rrt':>4} {'sims':>4} {'err mm med/max':>15} {'yaw deg max':>11} {'contacts':>8}"
    )
    print(header)
    print("-" * len(header))
    for name, drawn, reach, ok, times, rrt, errs, yaws, contacts, sims in rows + [
        (
            "all",
            sum(r[1] for r in rows),
            all_reach,
            all_ok,
            all_times,
            all_rrt,
            all_err,
            all_yaw,
            all_contacts,
            sum(r[9] for r in rows),
        )
    ]:
        p90 = f"{np.percentile(times, 90):.2f}" if times else "-"
        err = f"{med([e * 1000 for e in errs])}/{mx(errs, 1000)}" if errs else "-"
        print(
            f"{name:22} {drawn:5d} {reach:5d} {ok:7d} {med(times):>6} {p90:>6} {rrt:4d} "
            f"{sims:4d} {err:>15} {mx(yaws):>11} {contacts:8d}"
        )
    rate = 100.0 * all_ok / all_reach if all_reach else float("nan")
    print(
        f"\nplanning success {rate:.1f} % of reachable placements (target >= 99 %); "
        f"median plan {med(all_times)} s per pick-and-place (target <= 2 s); "
        f"executed error max {mx(all_err, 1000)} mm / {mx(all_yaw)} deg (target 10 mm / 5 deg); "
        f"runs with arm contact {all_contacts} (target 0)"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
