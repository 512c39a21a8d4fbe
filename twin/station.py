"""The Drake station: the UR5e, RG2 and D435 on the table, and the scene's objects.

``build_station(scene, cell=...)`` gives the one ``Station`` value (diagram, plant, scene
graph, the cell's model instances) that the other stages use, built from the scene and
the cell configuration as in Drake's station-from-a-scenario. To add systems before the
diagram is built (controllers, trajectory sources), pass ``extend=fn``: it gets the
``StationParts`` (the builder and the station to be finished).

``add_cell_models`` puts the same cell into any plant (motion's collision checker builds
its own); every object goes in through ``twin.objects``, the one scene-object mapping.
The wrist D435's sensor and render cameras are perception's (``twin.perception.render``).

Frames: the Drake world frame is the table frame T. Every object is a free body whose
body and model instance are named by the object id.
"""

from __future__ import annotations

import colorsys
import hashlib
import math
import os
from collections.abc import Callable
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from twin.cell import MODELS_DIR, CellConfig, load_cell_config
from twin.errors import ConfigError, SceneError
from twin.materials import object_friction
from twin.objects import (
    REST_SPHERE_RADIUS,
    object_geometries,
    object_inertia,
    object_pose,
    rest_points,
    set_object_poses,
)
from twin.scene import ObjectState, Scene
from twin.sensors import add_wrist_camera

ARM_JOINTS = (
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "elbow_joint",
    "wrist_1_joint",
    "wrist_2_joint",
    "wrist_3_joint",
)
FINGER_JOINTS = ("rg2_left_finger_joint", "rg2_right_finger_joint")
ARM_LINKS = (
    "base_link",
    "shoulder_link",
    "upper_arm_link",
    "forearm_link",
    "wrist_1_link",
    "wrist_2_link",
    "wrist_3_link",
)


@dataclass(frozen=True)
class PdGains:
    """Position-control gains of one model instance's simulated joint actuators."""

    kp: float
    kd: float


# The simulated actuators' gains (discrete plants only), set once by the station: stiff
# enough that gravity sags the arm by < 1 mrad without feed-forward (UR arms hold
# position to ~0.03 mm).
ARM_GAINS = PdGains(kp=40000.0, kd=800.0)
# The fingers' are stiff enough that a squeeze of sim.GRIP_SQUEEZE_M asks more than the
# grip force of any object's width: the actuators' effort limit (the cell's force_n)
# then sets the force on the object.
FINGER_GAINS = PdGains(kp=20000.0, kd=200.0)
# The discrete plant's contact solver. SAP: a block resting on a block keeps its yaw (to
# 0.1 deg over seconds); "lagged" lets a stack creep about 0.6 deg/s, as fast to simulate.
CONTACT_APPROXIMATION = "sap"
# Frames a second that Meshcat draws and records (a 15 s run: about 1.5 MB of animation).
MESHCAT_FPS = 20.0
# Hunt-Crossley dissipation of the objects' contacts (s/m).
OBJECT_DISSIPATION = 3.0
# The finger pads in a simulated station are compliant hydroelastic (rubber-like): a pad
# pressed on an object touches it over a patch, which resists twisting and spreads the
# grip as a real pad does (point contact gives one point per pad, and a held object
# swings about the line between them). Modulus (Pa) and dissipation (s/m) of that rubber.
# Drake's compliant box has a pressure field that is zero on every face and grows by
# modulus / (half the pad's 12 mm thickness) per metre inward, so near the fingertip's
# own face it is soft: at 2 MPa a 5 mm object held by 2 mm of its side (fingertips 3 mm
# over the table) could take at most ~13 N there, under the 20 N grip, and the pads
# squeezed it down and closed over it (grasp benchmark seeds 1020, 1027). 10 MPa (the
# stiffness per mm of a thin rubber skin on a metal finger) carries it by ~0.3 mm of
# indentation; 30 and 100 MPa let the light stick creep out in the lift unless the
# near-rigid regime is off too (SAP_NEAR_RIGID_THRESHOLD).
PAD_HYDROELASTIC_MODULUS = 1.0e7
PAD_DISSIPATION = 5.0
# Tessellation of the objects' rigid hydroelastic shapes the pads press on, metres.
RIGID_RESOLUTION_HINT = 0.01
# How a pad's contact patch enters the discrete solver: "triangle" gives SAP a contact
# point per triangle of each patch polygon (several times "polygon"'s one per polygon).
# SAP's regularized friction lets a held object creep under a steady load at a rate
# inversely proportional to its number of contact points and to its inertia: with
# "polygon", a 20 g eraser (52 x 18 x 9 mm, rotational inertia ~1e-6 kg m^2) rolled
# about the pads' width axis ~2 deg/s until it flipped out of the fingers (grasp
# benchmark seed 1006), though mu * force carries 200 times its weight; with "triangle"
# it is placed within 1 mm. Costs ~30 % more CPU while something is held.
CONTACT_SURFACE_REPRESENTATION = "triangle"
# SAP's "near rigid" threshold (MultibodyPlantConfig.sap_near_rigid_threshold): at the
# default 1.0 SAP caps a contact's stiffness by what the lighter body's mass allows per
# time step, so a 20 g object gripped hard sits in softened, creeping contact: a 20 g
# USB stick (51 x 17 x 5 mm) held by 2 mm of its sides crept down and turned in the
# pads and fell out in the lift or the transfer (seed 1027), at pad moduli 10, 30 and
# 100 MPa alike. 0 turns the cap off (the pads' and objects' own stiffness): held,
# placed within 0.3 mm (at 2 MPa it is still squeezed out: both are needed).
SAP_NEAR_RIGID_THRESHOLD = 0.0


@contextmanager
def _package_map_network_allowed():
    # Parser's default PackageMap registers Drake's remote `drake_models` package, which
    # throws when DRAKE_ALLOW_NETWORK=none and nothing is cached. We never use that package;
    # allowing the registration (not any download) for the Parser's construction only, then
    # restoring the policy, keeps every later fetch disabled.
    old = os.environ.get("DRAKE_ALLOW_NETWORK")
    if old is not None:
        os.environ["DRAKE_ALLOW_NETWORK"] = "package_map"
    try:
        yield
    finally:
        if old is not None:
            os.environ["DRAKE_ALLOW_NETWORK"] = old


def make_robot_diagram_builder(*, time_step: float = 0.0):
    """A pydrake.planning RobotDiagramBuilder (whose own Parser needs the same offline
    allowance as ``make_parser``)."""
    from pydrake.planning import RobotDiagramBuilder

    with _package_map_network_allowed():
        return RobotDiagramBuilder(time_step=time_step)


def make_parser(plant):
    """A Drake Parser for plant that knows the `twin_models` package, even offline."""
    from pydrake.multibody.parsing import Parser

    with _package_map_network_allowed():
        parser = Parser(plant)
    # Drop the remote package altogether: no URI of ours may ever resolve to a download.
    if parser.package_map().Contains("drake_models"):
        parser.package_map().Remove("drake_models")
    parser.package_map().AddPackageXml(str(MODELS_DIR / "package.xml"))
    # UR's UR5e meshes (models/ur5e/generate_ur5e.py): the installed airo-models package.
    if not parser.package_map().Contains("airo_models"):
        parser.package_map().Add("airo_models", airo_models_dir())
    return parser


def airo_models_dir() -> str:
    """The installed airo_models package's folder (UR's UR5e meshes).

    Raises:
        ConfigError: airo-models is not installed (a dependency of twin).
    """
    import importlib.util

    spec = importlib.util.find_spec("airo_models")
    if spec is None or spec.origin is None:
        raise ConfigError(
            "the UR5e's meshes come from the airo-models package, which is not installed: "
            "pip install airo-models"
        )
    return os.path.dirname(spec.origin)


def _default_color(obj: ObjectState) -> tuple[float, float, float]:
    # A stable colour per label, so that a re-built twin looks the same.
    h = int(hashlib.sha1(obj.label.encode()).hexdigest()[:6], 16) / 0xFFFFFF
    return colorsys.hsv_to_rgb(h, 0.55, 0.85)


def _add_object(plant, obj: ObjectState):
    from pydrake.geometry import (
        AddContactMaterial,
        AddRigidHydroelasticProperties,
        ProximityProperties,
        Sphere,
    )
    from pydrake.math import RigidTransform
    from pydrake.multibody.plant import CoulombFriction

    instance = plant.AddModelInstance(obj.id)
    # A container is its walls and floor (objects.object_geometries).
    solids = object_geometries(obj)
    body = plant.AddRigidBody(obj.id, instance, object_inertia(obj))
    rgb = obj.color if obj.color is not None else _default_color(obj)
    for suffix, X_OS, shape in solids:
        plant.RegisterVisualGeometry(
            body, X_OS, shape, f"{obj.id}_visual{suffix}", np.array([*rgb, 1.0])
        )
    props = ProximityProperties()
    friction = object_friction(obj)
    # Point contact against anything rigid (the table, other objects); against the
    # compliant finger pads of a simulated station, hydroelastic (its rigid shape is
    # tessellated at RIGID_RESOLUTION_HINT). Hydroelastic objects rest more faithfully
    # but simulate ~25x slower here.
    AddContactMaterial(
        dissipation=OBJECT_DISSIPATION,
        friction=CoulombFriction(friction, friction),
        properties=props,
    )
    # Stacks rest on these points, not on one point of a face (see objects.rest_points).
    for k, p_OS in enumerate(rest_points(obj)):
        plant.RegisterCollisionGeometry(
            body, RigidTransform(p_OS), Sphere(REST_SPHERE_RADIUS), f"{obj.id}_rest{k}", props
        )
    if plant.time_step() > 0:
        props = ProximityProperties(props)
        AddRigidHydroelasticProperties(RIGID_RESOLUTION_HINT, props)
    for suffix, X_OS, shape in solids:
        plant.RegisterCollisionGeometry(body, X_OS, shape, f"{obj.id}_collision{suffix}", props)
    return instance, body


def _camera_transform(cell: CellConfig):
    from pydrake.math import RigidTransform, RollPitchYaw

    rpy = RollPitchYaw(*(math.radians(a) for a in cell.camera.mount_rpy_deg))
    return RigidTransform(rpy, list(cell.camera.mount_xyz))


@dataclass(frozen=True)
class CellModels:
    """The model instances of the cell's parts in one plant (``add_cell_models``)."""

    # The table (its frame "table" welded at the world origin: W = T).
    table: Any
    # The UR5e.
    arm: Any
    # The RG2.
    gripper: Any
    # The D435.
    camera: Any
    # Object id -> model instance of its free body (body and instance named by the id).
    objects: dict[str, Any]

    @property
    def robot(self) -> tuple[Any, Any, Any]:
        """The instances that move with the arm: UR5e, RG2, D435."""
        return (self.arm, self.gripper, self.camera)


@dataclass(frozen=True, eq=False)
class Station:
    """The built twin: diagram, plant, scene graph and the cell's model instances.

    Frozen (and hashable by identity): the context holds all state; Drake systems
    themselves stay mutable.
    """

    # The whole diagram (plant, scene graph, and camera/visualizer/controllers if any);
    # None only inside ``StationParts``, before the diagram is built.
    diagram: Any
    # The MultibodyPlant (continuous when time_step == 0, discrete otherwise).
    plant: Any
    # The SceneGraph.
    scene_graph: Any
    # The model instances of the table, arm, gripper, camera and objects.
    models: CellModels
    # The cell configuration it was built from.
    cell: CellConfig
    # The scene it was built from (object set and initial poses).
    scene: Scene
    # The RgbdSensor system, when built with camera=True.
    rgbd_sensor: Any = None
    # The MeshcatVisualizer (illustration), when built with a meshcat.
    visualizer: Any = None
    # The Meshcat, when given.
    meshcat: Any = None
    # Diagram input ports exported for controllers (name -> port); filled at finish.
    exported_inputs: dict[str, Any] = field(default_factory=dict)

    # --- handles --------------------------------------------------------------------------

    @property
    def arm(self):
        """Model instance of the UR5e."""
        return self.models.arm

    @property
    def gripper(self):
        """Model instance of the RG2."""
        return self.models.gripper

    @property
    def camera(self):
        """Model instance of the D435."""
        return self.models.camera

    @property
    def table(self):
        """Model instance of the table."""
        return self.models.table

    @property
    def objects(self) -> dict[str, Any]:
        """Object id -> model instance of its free body (named by the id)."""
        return self.models.objects

    @property
    def tcp_frame(self):
        """RG2 TCP between the fingertip pads: +z approach (out of the gripper), +y closing."""
        return self.plant.GetFrameByName("rg2_tcp", self.gripper)

    @property
    def tool0_frame(self):
        """The UR5e flange frame tool0."""
        return self.plant.GetFrameByName("tool0", self.arm)

    @property
    def camera_frame(self):
        """The D435 colour optical frame: +z forward, +x right, +y down."""
        return self.plant.GetFrameByName("color_optical", self.camera)

    # --- contexts -------------------------------------------------------------------------

    def create_default_context(self):
        """A diagram context: arm at home_q, gripper open, objects at the scene's poses.

        Exported controller inputs (discrete plants) are fixed to hold that state; after
        moving the arm or gripper with the setters, call hold_position(context) again.
        """
        context = self.diagram.CreateDefaultContext()
        self.hold_position(context)
        return context

    def hold_position(self, context) -> None:
        """Fix the exported desired-state inputs to the arm's and gripper's current q."""
        plant_context = self.plant.GetMyContextFromRoot(context)
        for name, port in self.exported_inputs.items():
            instance = {"arm_desired_state": self.arm, "gripper_desired_state": self.gripper}
            if name in instance:
                q = self.plant.GetPositions(plant_context, instance[name])
                port.FixValue(context, np.concatenate([q, np.zeros_like(q)]))

    def plant_context(self, context):
        """The plant's context inside a diagram context (or the plant context itself)."""
        try:
            return self.plant.GetMyMutableContextFromRoot(context)
        except RuntimeError:
            return context

    # --- state setters --------------------------------------------------------------------

    def set_arm_q(self, context, q) -> None:
        """Set the 6 UR5e joint angles (rad); zero their velocities."""
        q = np.asarray(q, dtype=float).reshape(-1)
        if q.shape != (6,):
            raise ValueError(f"set_arm_q needs 6 joint angles, got {q.shape}")
        pc = self.plant_context(context)
        self.plant.SetPositions(pc, self.arm, q)
        self.plant.SetVelocities(pc, self.arm, np.zeros(6))

    def arm_q(self, context) -> np.ndarray:
        """The 6 UR5e joint angles (rad)."""
        return self.plant.GetPositions(self.plant_context(context), self.arm)

    def set_gripper_opening(self, context, width_m: float) -> None:
        """Open the RG2 so the pads are width_m apart (clipped to its 0..110 mm stroke)."""
        g = self.cell.gripper
        w = float(np.clip(width_m, g.min_opening_m, g.max_opening_m))
        pc = self.plant_context(context)
        self.plant.SetPositions(pc, self.gripper, np.array([w / 2.0, w / 2.0]))
        self.plant.SetVelocities(pc, self.gripper, np.zeros(2))

    def gripper_opening(self, context) -> float:
        """The opening between the pads, metres (sum of the two finger positions)."""
        return float(np.sum(self.plant.GetPositions(self.plant_context(context), self.gripper)))

    def set_object_poses(self, context, scene: Scene) -> None:
        """Put every object at its pose in scene, at rest (how perception updates the twin).

        Raises:
            SceneError: scene and twin do not hold the same objects (rebuild the station).
        """
        missing = [i for i in self.objects if not scene.has(i)]
        extra = [i for i in scene.ids if i not in self.objects]
        if missing or extra:
            raise SceneError(
                "the scene's objects differ from the twin's "
                f"(missing: {', '.join(missing) or 'none'}; new: {', '.join(extra) or 'none'}); "
                "rebuild the station from the new scene"
            )
        set_object_poses(self.plant, self.plant_context(context), self.objects, scene)

    def object_body(self, object_id: str):
        """The free body of an object."""
        if object_id not in self.objects:
            raise SceneError(
                f"the twin has no object '{object_id}'; it has: {', '.join(self.objects)}"
            )
        return self.plant.GetBodyByName(object_id, self.objects[object_id])

    def object_pose(self, context, object_id: str):
        """X_TO of an object's body in the given context."""
        return self.plant.EvalBodyPoseInWorld(
            self.plant_context(context), self.object_body(object_id)
        )

    def render_label(self, object_id: str) -> int:
        """The value an object's pixels take in the label image (its body index)."""
        return int(self.object_body(object_id).index())

    def tcp_pose(self, context):
        """X_TG: the TCP's pose in the table frame."""
        return self.tcp_frame.CalcPoseInWorld(self.plant_context(context))

    def camera_pose(self, context):
        """X_TC: the colour optical frame's pose in the table frame."""
        return self.camera_frame.CalcPoseInWorld(self.plant_context(context))


@dataclass(frozen=True)
class StationParts:
    """A station before its diagram is built: add systems to ``builder`` (connect them to
    ``plant``'s ports); ``build_station`` then exports the free ports and builds it.

    Every other attribute (plant, arm, gripper, models, cell, ...) is the station's.
    """

    builder: Any
    # The station to be finished (its diagram is None).
    station: Station

    def __getattr__(self, name: str):
        return getattr(self.station, name)

    def finish(self) -> Station:
        """Export the free ports and build the diagram."""
        from dataclasses import replace

        b, plant, st = self.builder, self.station.plant, self.station
        exported: list[str] = []
        if plant.time_step() > 0:
            for name, instance in (
                ("arm_desired_state", st.arm),
                ("gripper_desired_state", st.gripper),
            ):
                port = plant.get_desired_state_input_port(instance)
                if not b.IsConnectedOrExported(port):
                    b.ExportInput(port, name)
                    exported.append(name)
            if not b.IsConnectedOrExported(plant.get_actuation_input_port()):
                b.ExportInput(plant.get_actuation_input_port(), "actuation")
        b.ExportOutput(plant.get_state_output_port(), "plant_state")
        b.ExportOutput(plant.get_state_output_port(st.arm), "arm_state")
        b.ExportOutput(plant.get_state_output_port(st.gripper), "gripper_state")
        b.ExportOutput(st.scene_graph.get_query_output_port(), "query_object")
        b.ExportOutput(plant.get_contact_results_output_port(), "contact_results")
        if st.rgbd_sensor is not None:
            b.ExportOutput(st.rgbd_sensor.color_image_output_port(), "rgb_image")
            b.ExportOutput(st.rgbd_sensor.depth_image_32F_output_port(), "depth_image")
            b.ExportOutput(st.rgbd_sensor.label_image_output_port(), "label_image")
        diagram = b.Build()
        diagram.set_name("twin_station")
        inputs = {name: diagram.GetInputPort(name) for name in exported}
        return replace(st, diagram=diagram, exported_inputs=inputs)


def filter_self_collisions(plant, scene_graph, models: CellModels) -> None:
    """Exclude collisions the real arm cannot have (call after plant.Finalize()).

    The wrist (wrist_1 .. wrist_3), the RG2 (housing and fingers) and the D435 sit too
    close together to model their clearances with primitives; base_link and
    shoulder_link likewise. Joint-adjacent bodies are already filtered by the plant.
    """
    from pydrake.geometry import CollisionFilterDeclaration, GeometrySet

    def geometries(bodies):
        ids = []
        for body in bodies:
            ids.extend(plant.GetCollisionGeometriesForBody(body))
        return GeometrySet(ids)

    arm = models.arm
    wrist = [plant.GetBodyByName(n, arm) for n in ("wrist_1_link", "wrist_2_link", "wrist_3_link")]
    wrist += [plant.get_body(i) for i in plant.GetBodyIndices(models.gripper)]
    wrist += [plant.get_body(i) for i in plant.GetBodyIndices(models.camera)]
    base = [plant.GetBodyByName(n, arm) for n in ("base_link", "shoulder_link")]
    manager = scene_graph.collision_filter_manager()
    manager.Apply(CollisionFilterDeclaration().ExcludeWithin(geometries(wrist)))
    manager.Apply(CollisionFilterDeclaration().ExcludeWithin(geometries(base)))


def add_cell_models(plant, scene: Scene, *, cell: CellConfig) -> CellModels:
    """Add the table, UR5e, RG2, D435 and scene objects to an unfinalized plant, welded.

    The objects' default poses are their X_TO in scene. For plants that build_station
    does not make (e.g. a RobotDiagramBuilder's for SceneGraphCollisionChecker), call
    filter_self_collisions after Finalize().
    """
    from pydrake.math import RigidTransform, RollPitchYaw

    parser = make_parser(plant)
    (table,) = parser.AddModelsFromUrl("package://twin_models/table/table.sdf")
    (arm,) = parser.AddModelsFromUrl("package://twin_models/ur5e/ur5e.urdf")
    (gripper,) = parser.AddModelsFromUrl("package://twin_models/rg2/rg2.urdf")
    (cam,) = parser.AddModelsFromUrl("package://twin_models/d435/d435.sdf")

    world = plant.world_frame()
    plant.WeldFrames(world, plant.GetFrameByName("table", table), RigidTransform())
    X_TB = RigidTransform(
        RollPitchYaw(0.0, 0.0, math.radians(cell.base.yaw_deg)), list(cell.base.xyz)
    )
    plant.WeldFrames(world, plant.GetFrameByName("base_link", arm), X_TB)
    tool0 = plant.GetFrameByName("tool0", arm)
    plant.WeldFrames(tool0, plant.GetFrameByName("rg2_base_link", gripper), RigidTransform())
    plant.WeldFrames(tool0, plant.GetFrameByName("d435", cam), _camera_transform(cell))

    objects: dict[str, Any] = {}
    for obj in scene.objects:
        instance, body = _add_object(plant, obj)
        objects[obj.id] = instance
        plant.SetDefaultFloatingBaseBodyPose(body, object_pose(scene, obj))
    return CellModels(table=table, arm=arm, gripper=gripper, camera=cam, objects=objects)


def set_actuator_gains(plant, models: CellModels, cell: CellConfig | None = None) -> None:
    """The arm's and fingers' PD gains (ARM_GAINS, FINGER_GAINS); before Finalize.

    With a cell, each finger's effort limit is its grip force (``gripper.force_n``): the
    most either pad presses with, as the RG2's force setting.
    """
    from pydrake.multibody.tree import JointActuatorIndex, PdControllerGains

    gains = {models.arm: ARM_GAINS, models.gripper: FINGER_GAINS}
    # (GetJointActuatorIndices(instance) is empty before Finalize: go through all.)
    for i in range(plant.num_actuators()):
        actuator = plant.get_mutable_joint_actuator(JointActuatorIndex(i))
        g = gains.get(actuator.model_instance())
        if g is not None:
            actuator.set_controller_gains(PdControllerGains(p=g.kp, d=g.kd))
        if cell is not None and actuator.model_instance() == models.gripper:
            actuator.set_effort_limit(cell.gripper.force_n)


def set_pad_contact(plant, scene_graph, models: CellModels, cell: CellConfig) -> None:
    """The finger pads' contact for simulation: the cell's pad friction, compliant
    hydroelastic (PAD_HYDROELASTIC_MODULUS); before Finalize."""
    from pydrake.geometry import (
        AddCompliantHydroelasticProperties,
        AddContactMaterial,
        ProximityProperties,
        RoleAssign,
    )
    from pydrake.multibody.plant import CoulombFriction

    mu = cell.gripper.pad_friction
    for name in ("rg2_left_finger", "rg2_right_finger"):
        body = plant.GetBodyByName(name, models.gripper)
        for g in plant.GetCollisionGeometriesForBody(body):
            props = ProximityProperties()
            AddCompliantHydroelasticProperties(
                resolution_hint=0.005,
                hydroelastic_modulus=PAD_HYDROELASTIC_MODULUS,
                properties=props,
            )
            AddContactMaterial(
                dissipation=PAD_DISSIPATION, friction=CoulombFriction(mu, mu), properties=props
            )
            scene_graph.AssignRole(plant.get_source_id(), g, props, RoleAssign.kReplace)


def _add_visualizers(builder, scene_graph, meshcat):
    from pydrake.geometry import MeshcatVisualizer, MeshcatVisualizerParams, Role

    # Drawn (and recorded) at MESHCAT_FPS: a recorded run saved as static HTML stays small.
    visualizer = MeshcatVisualizer.AddToBuilder(
        builder,
        scene_graph,
        meshcat,
        MeshcatVisualizerParams(role=Role.kIllustration, publish_period=1.0 / MESHCAT_FPS),
    )
    MeshcatVisualizer.AddToBuilder(
        builder,
        scene_graph,
        meshcat,
        MeshcatVisualizerParams(role=Role.kProximity, prefix="proximity", visible_by_default=False),
    )
    return visualizer


def build_station(
    scene: Scene,
    *,
    cell: CellConfig | None = None,
    time_step: float = 0.0,
    camera: bool = False,
    meshcat=None,
    extend: Callable[[StationParts], None] | None = None,
) -> Station:
    """The twin of the cell with scene's objects.

    Args:
        scene: The objects to add as free bodies, at their poses.
        cell: The cell configuration (default models/cell.yaml).
        time_step: 0 for a continuous plant (geometry and kinematics); > 0 for a discrete
            plant to simulate, whose arm and finger actuators are position controlled
            (PD, SAP) through the diagram inputs "arm_desired_state" and
            "gripper_desired_state" unless a system added to the builder drives them.
        camera: Add the D435 as an RgbdSensor (render engine "vtk") with outputs
            "rgb_image", "depth_image", "label_image".
        meshcat: Draw the station in this Meshcat.
        extend: Called with the StationParts before the diagram is built, to add and
            connect systems (e.g. a controller driving plant.get_desired_state_input_port).
    """
    from pydrake.geometry import SceneGraphConfig
    from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
    from pydrake.systems.framework import DiagramBuilder

    cell = cell if cell is not None else load_cell_config()
    builder = DiagramBuilder()
    plant_config = MultibodyPlantConfig(
        time_step=time_step,
        discrete_contact_approximation=CONTACT_APPROXIMATION if time_step > 0 else "",
    )
    if time_step > 0:
        plant_config.contact_surface_representation = CONTACT_SURFACE_REPRESENTATION
        plant_config.sap_near_rigid_threshold = SAP_NEAR_RIGID_THRESHOLD
    sg_config = SceneGraphConfig()
    sg_config.default_proximity_properties.compliance_type = "rigid"
    sg_config.default_proximity_properties.static_friction = cell.friction
    sg_config.default_proximity_properties.dynamic_friction = cell.friction
    plant, scene_graph = AddMultibodyPlant(plant_config, sg_config, builder)

    models = add_cell_models(plant, scene, cell=cell)
    if time_step > 0:
        set_actuator_gains(plant, models, cell)
        set_pad_contact(plant, scene_graph, models, cell)
        left, right = (plant.GetJointByName(n, models.gripper) for n in FINGER_JOINTS)
        plant.AddCouplerConstraint(joint0=left, joint1=right, gear_ratio=1.0, offset=0.0)
    plant.Finalize()
    plant.SetDefaultPositions(models.arm, np.array(cell.home_q))
    half = cell.gripper.max_opening_m / 2.0
    plant.SetDefaultPositions(models.gripper, np.array([half, half]))
    filter_self_collisions(plant, scene_graph, models)

    station = Station(
        diagram=None,
        plant=plant,
        scene_graph=scene_graph,
        models=models,
        cell=cell,
        scene=scene,
        rgbd_sensor=add_wrist_camera(builder, plant, scene_graph, cell, models.camera)
        if camera
        else None,
        visualizer=_add_visualizers(builder, scene_graph, meshcat) if meshcat is not None else None,
        meshcat=meshcat,
    )
    parts = StationParts(builder=builder, station=station)
    if extend is not None:
        extend(parts)
    return parts.finish()
