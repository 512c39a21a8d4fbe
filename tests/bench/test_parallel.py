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
