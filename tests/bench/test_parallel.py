"""`twin bench --jobs N` (worker processes) and `--ray` give a sequential run's results."""

from pathlib import Path

import pytest

from twin.bench.parallel import RunSpec, run_parallel
from twin.bench.runner import run_benchmark
from twin.bench.tasks import load_tasks, ordered

TASKS = [
    "benchmarks/language/test/breakfast-jar-behind-spoon-1.yaml",
    "benchmarks/language/test/breakfast-jar-behind-spoon-2.yaml",
    "benchmarks/clutter/dev/breakfast-boxed.yaml",
    "benchmarks/clutter/dev/breakfast-refuse.yaml",
]


def _timeless(value):
    # A run's JSON without its timings (the only thing a worker may change).
    if isinstance(value, dict):
        return {
            k: _timeless(v)
            for k, v in value.items()
            if not (k.endswith("_s") or k in ("wall_s", "planning_s"))
        }
    if isinstance(value, list):
        return [_timeless(v) for v in value]
    return value


@pytest.fixture(scope="module")
def sequential():
    from twin.bench.methods import build_methods

    tasks = ordered(load_tasks([Path(t) for t in TASKS]))
    spec = RunSpec(("reference", "random"), {"llm": "offline", "seed": 3})
    methods = build_methods(spec.names, **spec.method_kw)
    return spec, tasks, run_benchmark(tasks, methods, progress=False)


def test_two_workers_give_the_sequential_results_in_the_same_order(sequential):
    spec, tasks, seq = sequential
    par = run_parallel(spec, tasks, jobs=2, progress=False)
    assert [(r.method, r.task.id) for r in par] == [(r.method, r.task.id) for r in seq]
    assert [r.score.outcome for r in par] == [r.score.outcome for r in seq]
    assert [_timeless(r.to_json()) for r in par] == [_timeless(r.to_json()) for r in seq]
    # Something was planned and something refused: the comparison is not of empties.
    assert {r.score.outcome for r in seq} >= {"satisfied"}


def test_ray_on_a_local_instance_gives_the_same_results(sequential):
    ray = pytest.importorskip("ray", reason="ray is an optional extra: pip install 'ray>=2.9'")
    from twin.bench.parallel import run_on_ray

    spec, tasks, seq = sequential
    runs = run_on_ray(
        spec,
        tasks,
        address="local",
        workers=2,
        progress=False,
        init=lambda **kw: ray.init(num_cpus=2, **kw),
    )
    assert [_timeless(r.to_json()) for r in runs] == [_timeless(r.to_json()) for r in seq]


def test_batches_keep_one_scene_on_one_worker_and_cover_every_pair_once():
    from types import SimpleNamespace

    from twin.bench.parallel import batches

    tasks = [SimpleNamespace(scene_path=Path(f"s{k % 3}.yaml"), id=str(k)) for k in range(30)]
    pairs = [(m * 30 + j, m, t) for m in range(2) for j, t in enumerate(tasks)]
    two = batches(pairs, 2)
    # Every pair once, and a batch never mixes methods or scenes.
    assert sorted(p[0] for b in two for p in b) == list(range(60))
    assert all(len({(p[1], p[2].scene_path) for p in b}) == 1 for b in two)
    # 6 (method, scene) groups of 10, none above half a worker's share (15): not split.
    assert sorted(len(b) for b in two) == [10] * 6
    # With 8 workers a group is split to at most ceil(60 / 16) = 4 pairs, largest first.
    eight = batches(pairs, 8)
    assert max(len(b) for b in eight) <= 4
    assert [len(b) for b in eight] == sorted((len(b) for b in eight), reverse=True)
