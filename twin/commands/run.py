"""`twin run`: perceive, plan, verify, plan the motion and execute it (sim or the real cell)."""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import replace

from twin.commands import plan as plan_command
from twin.commands import real_run
from twin.commands.plan import EXIT_FAILED, EXIT_FOR_STATUS, add_reasoning_arguments, summary


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "run",
        help="carry out an instruction: perceive, plan, verify, move (simulated or real)",
        description=(
            "Observe the scene with the twin's D435 (or take the file's scene with "
            "--no-perceive), plan and verify the instruction as `twin plan` does, plan the "
            "arm's collision-free motion, and execute it in the Drake simulation (--sim) or "
            "on the real UR5e (--real). A refused or failed plan moves nothing. Exit "
            "status: 0 done, 3 refused, 4 failed (planning, motion or execution), 2 bad "
            "option or file."
        ),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    where = parser.add_mutually_exclusive_group(required=True)
    where.add_argument("--sim", action="store_true", help="execute in the Drake simulation")
    where.add_argument("--real", action="store_true", help="execute on the real UR5e + RG2")
    add_reasoning_arguments(parser)
    parser.add_argument("--json", action="store_true", help="print the plan result + executed")
    parser.add_argument("--html", metavar="FILE", help="save the simulated run as a Meshcat page")
    parser.add_argument(
        "--no-perceive",
        action="store_true",
        help="use the scene file as it is instead of observing it with the twin's camera",
    )
    parser.add_argument(
        "--no-remember",
        action="store_true",
        help="do not record a verified, executed success in the experience memory",
    )
    parser.add_argument(
        "--no-look",
        action="store_true",
        help="open loop: do not look at the table after each pick-and-place",
    )
    parser.add_argument(
        "--disturb",
        action="append",
        metavar="SPEC",
        help="with --sim: make the simulated table disagree with the plan, once: "
        "nudge:ID:DX:DY (metres, after the first pick-and-place), slip:ID (the grasp slips), "
        "remove:ID (taken away after the first pick-and-place) or random:SEED; repeatable",
    )
    real = parser.add_argument_group("real cell (with --real)")
    real.add_argument("--robot-ip", metavar="IP", help="the UR controller's address")
    real.add_argument("--gripper-ip", metavar="IP", help="the RG2's compute box (Modbus TCP)")
    real.add_argument(
        "--execute", action="store_true", help="really move (default: a dry run that only checks)"
    )
    real.add_argument("--yes", action="store_true", help="do not ask before each pick-and-place")
    real.add_argument(
        "--speed",
        type=float,
        default=0.25,
        metavar="FRACTION",
        help="fraction of the planned speed on the real arm (default 0.25)",
    )
    real.add_argument("--hand-eye", metavar="FILE", help="hand-eye calibration YAML")
    real.add_argument(
        "--camera-serial",
        metavar="SERIAL",
        help="the wrist D435's serial number (default: the only RealSense attached)",
    )
    parser.set_defaults(func=run)


def _perceive(scene, cell) -> tuple[object, bool, list[str]]:
    # The observed scene, whether perception ran, and its warnings.
    from twin.perception.observe import observe_scene

    obs = observe_scene(scene, cell=cell)
    return obs.scene, True, list(obs.warnings)


def _pose_error(final, goal_scene, object_id: str) -> tuple[float, float]:
    a, b = final.get(object_id).pose, goal_scene.get(object_id).pose
    from twin.geometry import wrap_angle

    d_yaw = math.degrees(wrap_angle(a.yaw - b.yaw))
    return math.hypot(a.x - b.x, a.y - b.y), abs(d_yaw)


def _motion_summary(motion_plan, execution, plan_result, *, loop=None) -> str:
    lines = [
        f"motion: {len(motion_plan.picks)} pick-and-place(s), {motion_plan.duration_s:.1f} s of "
        f"arm motion, planned in {motion_plan.planning_s:.2f} s, least clearance "
        f"{motion_plan.min_clearance_m * 1000:.0f} mm"
    ]
    goal = loop.planned if loop is not None else plan_result.final_state
    seen = "seen" if loop is not None else "now"
    # Moved-aside bystanders too: each was a pick-and-place of its own.
    moved = (m.id for s in plan_result.steps for m in getattr(s, "executed_moves", s.moves))
    for object_id in dict.fromkeys(moved):
        if not execution.final.has(object_id) or not goal.has(object_id):
            lines.append(f"  {object_id} is not on the table")
            continue
        obj = execution.final.get(object_id)
        err, yaw_err = _pose_error(execution.final, goal, object_id)
        x, y, yaw = obj.pose.to_list()
        on = f" on {obj.on}" if obj.on else ""
        lines.append(
            f"  {object_id} {seen} at x={x:.3f} y={y:.3f} yaw={yaw:.0f} deg{on} "
            f"({err * 1000:.1f} mm, {yaw_err:.1f} deg from the plan)"
        )
    contact = (
        "no contact" if execution.collision_free else "CONTACT: " + "; ".join(execution.contacts)
    )
    lines.append(
        f"sim: {contact}, least clearance {execution.min_clearance_m * 1000:.0f} mm, "
        f"{execution.simulated_s:.1f} s simulated in {execution.wall_s:.1f} s"
    )
    return "\n".join(lines)


def real_options(args: argparse.Namespace):
    """The command line's real-cell options as the real executor takes them."""
    from datetime import UTC, datetime

    from twin.execution.real import DEFAULT_LOG_DIR, RealOptions

    # One command log for the whole run (the move to the look pose and the plan).
    stamp = datetime.now(UTC).strftime("%Y%m%d-%H%M%S")
    return RealOptions(
        robot_ip=args.robot_ip,
        gripper_ip=args.gripper_ip,
        execute=args.execute,
        yes=args.yes,
        speed=args.speed,
        hand_eye=args.hand_eye,
        log=getattr(args, "log", None) or DEFAULT_LOG_DIR / f"real-{stamp}.jsonl",
    )


def report(line: str) -> None:
    """Progress of a real run: on stderr, so that --json's stdout stays one document."""
    print(line, file=sys.stderr, flush=True)


def run(args: argparse.Namespace) -> int:
    from twin.errors import ExecutionError

    try:
        return _run(args)
    except ExecutionError as e:
        # The documented status of a failed execution (2 is for a bad option or file).
        print(f"twin run: {e}", file=sys.stderr)
        return EXIT_FAILED


def _run(args: argparse.Namespace) -> int:
    from twin.cell import load_cell_config
    from twin.errors import ConfigError, ExecutionError, PlanningError
    from twin.scene import load_scene

    if args.html and not args.sim:
        raise ConfigError("--html records the simulation: use it with --sim")
    if args.disturb and not args.sim:
        raise ConfigError("--disturb disturbs the simulated table: use it with --sim")
    if args.html:
        from twin.input_limits import check_output_file

        check_output_file(args.html, option="--html")
    # Said before anything is planned: the real run cannot start without its options.
    options = real_options(args) if args.real else None
    if args.real:
        from twin.commands.real_run import check_camera_library

        check_camera_library(args)
    cell = load_cell_config()
    truth = load_scene(args.scene)
    start_q, camera, notes = None, None, []
    if args.real:
        # Before anything slow: a wrong address ends here, within seconds. The motion then
        # starts from where the real arm is, which the executor checks again before moving.
        from twin.execution.real import preflight, read_arm_q

        preflight(options)
        start_q = read_arm_q(options)
        camera, why = real_run.open_camera(args)
        if camera is None and options.execute and not args.no_look:
            raise ExecutionError(f"refusing to move the arm without a look: {why}")
        notes = [why] if why else []

    # Reasoning first: it loads torch (sentence embeddings), which has crashed on import
    # after VTK rendering had loaded its libraries.
    reasoning = plan_command.reasoning_from_args(args)
    if args.no_perceive:
        observed, perceived = truth, False
    elif args.real:
        observed, perceived, seen_notes, start_q = real_run.look_at_start(
            args,
            options,
            cell=cell,
            scene=truth,
            q=start_q,
            camera=camera,
            report=report,
            confirm=real_run.terminal_confirm(),
        )
        notes += seen_notes
    else:
        observed, perceived, notes = _perceive(truth, cell)
    # Plan on what was observed: `twin plan`'s flow, from the observed scene.
    result = plan_command.plan_scene(args, observed, reasoning)
    extra = {"perceived": perceived, "notes": notes}
    if not result.ok:
        return _finish(args, replace(result, extra={**result.extra, **extra}), None, None)

    from twin.motion.planner import plan_motion
    from twin.station import build_station

    station = build_station(observed, cell=cell)
    try:
        motion_plan = plan_motion(station, result, start_q=start_q)
    except PlanningError as e:
        failed = replace(
            result,
            status="failed",
            reason=f"motion planning: {e}",
            extra={**result.extra, **extra},
        )
        return _finish(args, failed, None, None)
    extra["motion"] = {
        "picks": len(motion_plan.picks),
        "duration_s": round(motion_plan.duration_s, 3),
        "planning_s": round(motion_plan.planning_s, 3),
        "min_clearance_m": round(motion_plan.min_clearance_m, 4),
    }
    if args.real:
        return _run_real(
            args, options, cell, result, motion_plan, station, reasoning, extra, camera
        )
    meshcat = None
    if args.html:
        from twin.viz import start_meshcat

        meshcat = start_meshcat()
        section = result.extra.get("memory") if isinstance(result.extra, dict) else None
        if section:
            # A restore goal: its remembered places as ghosts beside the run.
            from twin.reasoning.preferences.view import draw_remembered

            draw_remembered(meshcat, truth, section)
    return _run_sim(args, cell, truth, result, motion_plan, reasoning, extra, meshcat=meshcat)


def _run_real(args, options, cell, result, motion_plan, station, reasoning, extra, camera) -> int:
    from twin.execution.closed_loop import LoopSetup
    from twin.execution.real import read_arm_q, run_real

    loop = None
    if camera is not None:
        loop = LoopSetup(
            camera=real_run.real_camera(camera, options, cell, lambda: read_arm_q(options)),
            replan=lambda scene: plan_command.plan_scene(args, scene, reasoning),
            plan_motion=plan_motion_on(cell),
        )
    try:
        done = run_real(
            options,
            plan_result=result,
            motion_plan=motion_plan,
            station=station,
            report=report,
            confirm=real_run.terminal_confirm(),
            loop=loop,
        )
    finally:
        if camera is not None:
            camera.close()
    real_run.wait_for_a_look(done, report)
    if done.loop is not None:
        execution = done.loop.execution()
        extra["executed"] = {**execution.to_json(), **done.loop.to_json()}
        if done.loop.status == "done" and done.loop.satisfied:
            extra.update(_remember(args, reasoning, done.loop.plan_result))
    elif done.execution is not None:
        extra["executed"] = done.execution.to_json()
        extra["notes"] = extra["notes"] + [
            "not remembered: nobody looked at the table afterwards (no camera)"
        ]
    result = replace(result, extra={**result.extra, **extra})
    if args.json:
        print(json.dumps(result.to_json(), indent=2))
    for line in _remembered_lines(extra):
        report(line)
    if done.loop is not None and done.loop.status != "done":
        print(f"twin run: stopped: {done.loop.reason}", file=sys.stderr)
        return EXIT_FAILED
    return 0


def plan_motion_on(cell):
    """The loop's motion planner: a station of the scene as seen, then plan_motion."""
    from twin.motion.planner import plan_motion
    from twin.station import build_station

    def plan(scene, plan_result, *, start_q):
        return plan_motion(build_station(scene, cell=cell), plan_result, start_q=start_q)

    return plan


def _disturbances(args, scene, result) -> list:
    from twin.execution.disturb import check_disturbance, parse_disturbance, random_disturbance

    picked = [m.id for s in result.steps for m in getattr(s, "executed_moves", s.moves)]
    out = []
    for spec in args.disturb or []:
        d = parse_disturbance(spec)
        if isinstance(d, int):
            d = random_disturbance(d, scene, picked)
        check_disturbance(d, scene, picked)
        out.append(d)
    return out


def _run_sim(args, cell, truth, result, motion_plan, reasoning, extra, *, meshcat) -> int:
    from twin.execution.sim_cell import SimCell

    world = SimCell(
        truth, cell=cell, disturbances=_disturbances(args, truth, result), meshcat=meshcat
    )
    if args.no_look or not extra["perceived"]:
        # Open loop: the whole plan at once, nobody looks (the executed state is the plant's).
        execution = world.execute(motion_plan, scene=result.initial)
        extra["executed"] = execution.to_json()
        extra["disturbances"] = [d.to_json() for d in world.applied]
        from twin.execution.closed_loop import LoopConfig, compare, final_relations, relations_hold

        if result.final_state is not None:
            # Nobody looks, but the plant's end state is known: say where it left the plan
            # (an object planned on a misperceived height is thrown, not set down).
            # Positions and supports only: the plant's box may be the perceived one with its
            # sides swapped and turned a quarter turn (the same box).
            config = LoopConfig()
            off = [
                d
                for d in compare(result.final_state, execution.final, config)
                if d.vanished or d.distance_m > config.tolerance_m or d.expected_on != d.observed_on
            ]
            extra["executed"]["off_plan"] = [d.to_json() for d in off]
            if off:
                print(
                    "twin run: the simulated table ended off the plan: "
                    + "; ".join(d.describe() for d in off[:3]),
                    file=sys.stderr,
                )

        for slip in execution.slips:
            print(f"twin run: {slip.describe()}", file=sys.stderr)
        # Nobody looked: the plant's own final state decides what is remembered.
        holds = relations_hold(execution.final, final_relations(result))
        if execution.completed and execution.collision_free and holds and not execution.slips:
            extra.update(_remember(args, reasoning, result))
        if meshcat is not None:
            from twin.viz import save_static_html

            save_static_html(meshcat, args.html)
        result = replace(result, extra={**result.extra, **extra})
        return _finish(args, result, motion_plan, execution)

    from twin.execution.closed_loop import LoopSetup, run_closed_loop

    setup = LoopSetup(
        camera=world,
        replan=lambda scene: plan_command.plan_scene(args, scene, reasoning),
        plan_motion=plan_motion_on(cell),
        on_look=_drawer(meshcat),
    )
    loop = run_closed_loop(result, arm=world, setup=setup, first=motion_plan)
    execution = loop.execution()
    extra["executed"] = {**execution.to_json(), **loop.to_json()}
    extra["disturbances"] = [d.to_json() for d in world.applied]
    if loop.status == "done" and loop.satisfied and execution.collision_free:
        # Only a table seen to satisfy the instruction is remembered.
        extra.update(_remember(args, reasoning, loop.plan_result))
    if meshcat is not None:
        from twin.viz import save_static_html

        save_static_html(meshcat, args.html)
    result = replace(result, extra={**result.extra, **extra})
    return _finish(args, result, motion_plan, execution, loop=loop)


def _drawer(meshcat):
    if meshcat is None:
        return None
    from twin.execution.loop_view import meshcat_drawer

    return meshcat_drawer(meshcat)


def _remember(args, reasoning, result, *, out=None) -> dict[str, list[str]]:
    # Learning from the past: a verified plan that was carried out becomes an experience
    # (deduplicated, written atomically) that later instructions can retrieve, under
    # "remembered"; its final table becomes a remembered arrangement, under
    # "remembered_arrangements" (two kinds of memory entry, kept apart).
    if args.no_remember or reasoning.store is None:
        return {}
    from twin.reasoning.memory import record_success

    experiences = [exp.id for exp in record_success(reasoning.store, result, source="robot")]
    arrangements: list[str] = []
    if result.ok and result.final_state is not None:
        # The executed success's final table is a remembered arrangement too ("like last
        # time"): the verified state the run carried out.
        from twin.reasoning.experience_store import record_arrangement

        arrangement = record_arrangement(
            reasoning.store, result.final_state, origin=f"twin run: {result.instruction}"
        )
        if arrangement is not None:
            arrangements.append(arrangement.id)
    remembered = {"remembered": experiences, "remembered_arrangements": arrangements}
    if out is not None:
        for line in _remembered_lines(remembered):
            print(line, file=out)
    return remembered


def _remembered_lines(extra) -> list[str]:
    return [f"remembered: experience {i}" for i in extra.get("remembered", [])] + [
        f"remembered: arrangement {i}" for i in extra.get("remembered_arrangements", [])
    ]


def _loop_summary(loop) -> str:
    lines = []
    for i, look in enumerate(loop.looks, 1):
        if not look.deviations:
            what = "as planned (within tolerance)"
        else:
            what = "; ".join(d.describe() for d in look.deviations)
        lines.append(f"look {i} (after moving {look.object_id}, {look.seconds:.2f} s): {what}")
        if look.action == "replan":
            lines.append("  re-planned the remaining steps from what is seen")
    seen = "satisfies" if loop.satisfied else "does NOT satisfy"
    lines.append(
        f"closed loop: {loop.status}, {loop.replans} re-plan(s); the table as seen {seen} "
        "the instruction"
    )
    return "\n".join(lines)


def _finish(args, result, motion_plan, execution, *, loop=None) -> int:
    if args.json:
        print(json.dumps(result.to_json(), indent=2))
    else:
        if result.extra.get("perceived", False):
            print("scene: observed with the twin's D435 at the look pose")
        else:
            print("scene: taken from the file (not perceived)")
        for note in result.extra.get("notes", []):
            print(f"perception: {note}")
        print(summary(result))
        if execution is not None:
            print(_motion_summary(motion_plan, execution, result, loop=loop))
            if loop is not None:
                print(_loop_summary(loop))
            if args.html:
                print(f"html: {args.html}")
            for line in _remembered_lines(result.extra):
                print(line)
    if not result.ok:
        print(f"twin run: {result.status}: {result.reason}", file=sys.stderr)
        return EXIT_FOR_STATUS.get(result.status, EXIT_FAILED)
    if loop is not None and loop.status != "done":
        print(f"twin run: stopped: {loop.reason}", file=sys.stderr)
        return EXIT_FAILED
    if execution is not None and not (execution.completed and execution.collision_free):
        print(
            "twin run: the simulated run touched the scene: " + "; ".join(execution.contacts),
            file=sys.stderr,
        )
        return EXIT_FAILED
    return 0
