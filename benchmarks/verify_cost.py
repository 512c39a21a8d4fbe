"""What verifying one proposed step costs, and what reusing the twins saves.

Prints, for the example scenes: building the full station (arm, gripper, camera: what a
naive check per proposal would build), building the geometry-only SceneGraph twin, one
geometry check on a reused twin, the whole TwinVerifier.verify without and with
reachability (station reused), and the first reachability check (station built).

    .venv/bin/python benchmarks/verify_cost.py --repeats 20
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ.setdefault("DRAKE_ALLOW_NETWORK", "none")


def _ms(samples: list[float]) -> str:
    return f"{statistics.median(samples) * 1000:8.2f} ms (median of {len(samples)})"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=20)
    args = parser.parse_args(argv)

    from twin.pipeline import apply_placements
    from twin.plan import Move, ParsedClause, StepProposal
    from twin.relations import Relation
    from twin.scene import Pose2, load_scene
    from twin.station import build_station
    from twin.verification import make_verifier
    from twin.verification.geometry import GeometryTwin, geometry_problems

    scene = load_scene(ROOT / "examples" / "scenes" / "kitchen_five.yaml")
    egg = scene.get("eggplant")
    proposal = StepProposal(
        "put the eggplant on the plate",
        (Move("eggplant", Pose2(0.0, 0.01, egg.pose.yaw), on="plate"),),
    )
    parsed = ParsedClause(proposal.clause, (Relation("on", ("eggplant", "plate")),), ("eggplant",))
    after = apply_placements(scene, proposal.placements)
    n = args.repeats

    build_station(scene)  # warm the imports and the model parser once
    station_build, twin_build, geometry, verify_geo, verify_all = [], [], [], [], []
    for _ in range(max(3, n // 4)):
        t = time.perf_counter()
        build_station(scene)
        station_build.append(time.perf_counter() - t)
    for _ in range(n):
        t = time.perf_counter()
        twin = GeometryTwin(scene)
        twin_build.append(time.perf_counter() - t)
    for i in range(n):
        moved = after.replaced(
            after.get("eggplant").moved(Pose2(0.01 * math.sin(i), 0.01, egg.pose.yaw), on="plate")
        )
        t = time.perf_counter()
        problems, _ = geometry_problems(moved, moved=["eggplant"], twin=twin)
        geometry.append(time.perf_counter() - t)
        assert not problems, problems
    v = make_verifier("twin", reachability=False)
    for _ in range(n + 1):
        t = time.perf_counter()
        checks = v.verify(before=scene, after=after, proposal=proposal, parsed=parsed)
        verify_geo.append(time.perf_counter() - t)
        assert all(c.ok for c in checks), checks
    verify_geo = verify_geo[1:]  # the first built the twin
    r = make_verifier("twin")
    t = time.perf_counter()
    r.verify(before=scene, after=after, proposal=proposal, parsed=parsed)
    first_reach = time.perf_counter() - t
    for _ in range(n):
        t = time.perf_counter()
        checks = r.verify(before=scene, after=after, proposal=proposal, parsed=parsed)
        verify_all.append(time.perf_counter() - t)
        assert all(c.ok for c in checks), checks

    print(f"verify_cost: {scene.name} ({len(scene.objects)} objects), one placement on the plate")
    print(f"  full station build (arm, RG2, D435, objects) {_ms(station_build)}")
    print(f"  geometry-only SceneGraph twin build          {_ms(twin_build)}")
    print(f"  geometry check on the reused twin            {_ms(geometry)}")
    print(f"  TwinVerifier.verify, no reachability (warm)  {_ms(verify_geo)}")
    print(f"  TwinVerifier.verify with reachability (warm) {_ms(verify_all)}")
    print(f"  first verify with reachability (builds)      {first_reach * 1000:8.2f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
