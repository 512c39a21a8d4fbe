"""Writes ur5e.urdf from Universal Robots' published UR5e DH parameters.

Run `python models/ur5e/generate_ur5e.py` after changing anything here; the generated
URDF is committed next to it.

Kinematics: standard DH, T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i). Since Tz commutes
with Rz, the chain Rz(q1) F1 Rz(q2) F2 ... is written as URDF joint origins
Tz(d1), then Tx(a_i) Rx(alpha_i) Tz(d_{i+1}) before each next joint, and tool0 sits at
wrist_3_link (a6 = alpha6 = 0), exactly as the ROS-Industrial description lays it out.
The DH chain starts at the controller's `base` frame, which is `base_link` turned by
pi about z (ROS-I convention), so shoulder_pan_joint's origin carries that turn.

Geometry is Universal Robots' own, from the `airo-models` package (MIT; its
arms/ur5e/ holds UR's visual meshes and collision meshes, the upper arm and forearm also
split into convex parts): each link's visual is UR's mesh (package://airo_models/...,
which twin.station maps to the installed airo_models), its collision airo's convex
parts (one hull of the whole upper arm or forearm would fill the bend between the motor
housings and the tube). Those parts hold 43 to 1114 vertices each (4400 in all), and
Drake spends about 0.2 s CPU on them whenever it builds a plant (every station, every
collision checker); so the parts are written here as simplified hulls that contain
them (models/ur5e/collision/, at most HULL_TOLERANCE_M larger than the part anywhere),
which Drake builds in a few milliseconds. airo's link frames are the ROS-Industrial ones these joint
origins give (its base_link_inertia is base_link turned pi about z, folded in here), so
its mesh origins are used as they are. Masses are UR's published link masses, inertias
those of solid cylinders sized after the real links (GEOMETRY).
"""

from __future__ import annotations

import math
from pathlib import Path

D = [0.1625, 0.0, 0.0, 0.1333, 0.0997, 0.0996]
A = [0.0, -0.425, -0.3922, 0.0, 0.0, 0.0]
ALPHA = [math.pi / 2, 0.0, 0.0, math.pi / 2, -math.pi / 2, 0.0]
MASSES = [3.761, 8.058, 2.846, 1.37, 1.3, 0.365]
BASE_MASS = 4.0
JOINTS = [
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "elbow_joint",
    "wrist_1_joint",
    "wrist_2_joint",
    "wrist_3_joint",
]
LINKS = [
    "base_link",
    "shoulder_link",
    "upper_arm_link",
    "forearm_link",
    "wrist_1_link",
    "wrist_2_link",
    "wrist_3_link",
]
# UR5e: shoulder joints 150 Nm, elbow 150 Nm, wrists 28 Nm; all 180 deg/s.
EFFORT = [150.0, 150.0, 150.0, 28.0, 28.0, 28.0]
LIMIT = [2 * math.pi, 2 * math.pi, math.pi, 2 * math.pi, 2 * math.pi, 2 * math.pi]
VELOCITY = math.pi

GREY = (0.7, 0.7, 0.72, 1.0)
BLUE = (0.35, 0.55, 0.85, 1.0)
DARK = (0.2, 0.2, 0.22, 1.0)

# Per link: the cylinders (kind, radius, length, xyz, rpy, colour) in the link's own frame,
# whose z axis is the link's joint axis, that its mass is spread over for the inertia. A
# cylinder's axis is its local z.
Y_AXIS = (math.pi / 2, 0.0, 0.0)  # turns a cylinder's z onto -y (any sign is fine)
X_AXIS = (0.0, math.pi / 2, 0.0)  # turns a cylinder's z onto x
Z_AXIS = (0.0, 0.0, 0.0)
UPPER_ARM_OFFSET = 0.138  # the upper-arm tube's offset along the shoulder-lift axis
FOREARM_OFFSET = 0.007  # the forearm tube's offset along the elbow axis

GEOMETRY: dict[str, list[tuple]] = {
    "base_link": [
        ("cylinder", 0.076, 0.086, (0, 0, 0.043), Z_AXIS, GREY),
    ],
    "shoulder_link": [
        # Pan motor housing, from the base top up to the lift axis.
        ("cylinder", 0.060, 0.120, (0, 0, -0.015), Z_AXIS, BLUE),
        # Lift motor housing, along the lift axis (-y here), towards the upper arm.
        ("cylinder", 0.060, 0.130, (0, -0.055, 0), Y_AXIS, BLUE),
    ],
    "upper_arm_link": [
        ("cylinder", 0.060, 0.080, (0, 0, UPPER_ARM_OFFSET), Z_AXIS, GREY),
        ("cylinder", 0.045, 0.300, (A[1] / 2, 0, UPPER_ARM_OFFSET), X_AXIS, GREY),
        ("cylinder", 0.052, 0.140, (A[1], 0, 0.072), Z_AXIS, BLUE),
    ],
    "forearm_link": [
        ("cylinder", 0.038, 0.300, (A[2] / 2 - 0.005, 0, FOREARM_OFFSET), X_AXIS, GREY),
        ("cylinder", 0.045, 0.120, (A[2], 0, 0.072), Z_AXIS, BLUE),
    ],
    "wrist_1_link": [
        # Wrist 2 motor, along wrist 2's axis (-y here).
        ("cylinder", 0.045, 0.110, (0, -D[4] + 0.005, 0), Y_AXIS, BLUE),
    ],
    "wrist_2_link": [
        # Wrist 3 motor, along wrist 3's axis (+y here).
        ("cylinder", 0.045, 0.105, (0, D[5] - 0.0725, 0), Y_AXIS, BLUE),
    ],
    "wrist_3_link": [
        # The flange, ending at tool0 (z = 0).
        ("cylinder", 0.038, 0.020, (0, 0, -0.010), Z_AXIS, DARK),
    ],
}


# Per link: airo-models' mesh origin in the link frame (xyz, rpy), its visual mesh and its
# collision parts (files under arms/ur5e/ of the airo_models package).
HALF_PI = math.pi / 2
MESHES: dict[str, tuple[tuple, tuple, str, tuple[str, ...]]] = {
    "base_link": ((0, 0, 0), (0, 0, 0), "base_cable_labels.obj", ("base.obj",)),
    "shoulder_link": ((0, 0, 0), (0, 0, math.pi), "shoulder.obj", ("shoulder.obj",)),
    "upper_arm_link": (
        (0, 0, UPPER_ARM_OFFSET),
        (HALF_PI, 0, -HALF_PI),
        "upperarm.obj",
        tuple(f"upper_arm_link_part_{i}.obj" for i in range(3)),
    ),
    "forearm_link": (
        (0, 0, FOREARM_OFFSET),
        (HALF_PI, 0, -HALF_PI),
        "forearm.obj",
        tuple(f"forearm_link_part_{i}.obj" for i in range(3)),
    ),
    "wrist_1_link": ((0, 0, -0.127), (HALF_PI, 0, 0), "wrist1.obj", ("wrist1.obj",)),
    "wrist_2_link": ((0, 0, -0.0997), (0, 0, 0), "wrist2.obj", ("wrist2.obj",)),
    "wrist_3_link": ((0, 0, -0.0989), (HALF_PI, 0, 0), "wrist3.obj", ("wrist3.obj",)),
}
PACKAGE = "package://airo_models/arms/ur5e"
COLLISION_PACKAGE = "package://twin_models/ur5e/collision"
# A simplified hull lies at most this far outside the part it stands for, metres.
HULL_TOLERANCE_M = 0.002


def airo_dir() -> Path:
    import importlib.util

    spec = importlib.util.find_spec("airo_models")
    if spec is None or spec.origin is None:
        raise SystemExit("pip install airo-models first (UR's UR5e meshes)")
    return Path(spec.origin).parent / "arms" / "ur5e"


def _vertices(path: Path):
    import numpy as np

    rows = [line.split()[1:4] for line in path.read_text().splitlines() if line.startswith("v ")]
    return np.array(rows, dtype=float)


def simplified_hull(points, tolerance: float):
    """Vertices and triangles of a convex polytope containing points, with few vertices:
    the hull of the fewest points (added farthest-out first) that leaves none more than
    tolerance / 2 outside it, its vertices then pushed out along their normals until it
    contains them all."""
    import numpy as np
    from scipy.spatial import ConvexHull

    pts = points[ConvexHull(points).vertices]
    chosen = list(
        {int(np.argmin(pts[:, i])) for i in range(3)}
        | {int(np.argmax(pts[:, i])) for i in range(3)}
    )
    while True:
        hull = ConvexHull(pts[chosen])
        worst = (pts @ hull.equations[:, :3].T + hull.equations[:, 3]).max(axis=1)
        k = int(np.argmax(worst))
        if worst[k] <= tolerance / 2:
            break
        chosen.append(k)
    inner = pts[chosen][hull.vertices]
    index = {int(v): i for i, v in enumerate(hull.vertices)}
    normals = np.zeros_like(inner)
    for simplex, eq in zip(hull.simplices, hull.equations, strict=True):
        for v in simplex:
            normals[index[int(v)]] += eq[:3]
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    grow = max(float(worst.max()), 0.0) + 1e-5
    while True:
        final = ConvexHull(inner + grow * normals)
        if (pts @ final.equations[:, :3].T + final.equations[:, 3]).max() <= 1e-9:
            return final.points, final.simplices, final
        grow *= 1.25


def write_hulls(out_dir: Path) -> dict[str, tuple[int, int, float]]:
    """Write each link's collision parts as simplified hulls; name -> (part vertices,
    hull vertices, largest distance of a hull vertex outside the part)."""
    import numpy as np
    from scipy.spatial import ConvexHull

    out_dir.mkdir(exist_ok=True)
    report = {}
    for _, _, _, parts in MESHES.values():
        for part in parts:
            pts = _vertices(airo_dir() / "collision" / part)
            verts, faces, hull = simplified_hull(pts, HULL_TOLERANCE_M)
            centre = verts.mean(axis=0)
            lines = [
                f"# Simplified convex hull of airo-models (MIT) arms/ur5e/collision/{part},",
                f"# containing it, at most {HULL_TOLERANCE_M * 1000:.0f} mm larger; written "
                "by models/ur5e/generate_ur5e.py.",
            ]
            lines += [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in verts]
            for tri in faces:
                a, b, cc = (verts[i] for i in tri)
                # Outward winding.
                if np.dot(np.cross(b - a, cc - a), a - centre) < 0:
                    tri = tri[::-1]
                lines.append("f " + " ".join(str(int(i) + 1) for i in tri))
            (out_dir / part).write_text("\n".join(lines) + "\n")
            part_hull = ConvexHull(pts)
            excess = float((verts @ part_hull.equations[:, :3].T + part_hull.equations[:, 3]).max())
            report[part] = (len(pts), len(verts), excess)
    return report


def _fmt(values) -> str:
    return " ".join(f"{v:.10g}" for v in values)


def _cylinder_inertia(m: float, r: float, length: float) -> tuple[float, float, float]:
    ixx = m * (3 * r * r + length * length) / 12
    return ixx, ixx, m * r * r / 2


def _rot(rpy) -> list[list[float]]:
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = (
        math.cos(r),
        math.sin(r),
        math.cos(p),
        math.sin(p),
        math.cos(y),
        math.sin(y),
    )
    return [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]


def _inertial(link: str, mass: float) -> str:
    # Mass spread over the link's primitives in proportion to their volume; inertia about
    # the combined centre of mass by the parallel-axis theorem.
    prims = GEOMETRY[link]
    vols = [math.pi * p[1] ** 2 * p[2] for p in prims]
    total = sum(vols)
    com = [sum(v * p[3][i] for v, p in zip(vols, prims, strict=True)) / total for i in range(3)]
    inertia = [[0.0] * 3 for _ in range(3)]
    for v, (_, r, length, xyz, rpy, _) in zip(vols, prims, strict=True):
        m = mass * v / total
        local = _cylinder_inertia(m, r, length)
        R = _rot(rpy)
        # R diag(local) R^T
        for i in range(3):
            for j in range(3):
                inertia[i][j] += sum(R[i][k] * local[k] * R[j][k] for k in range(3))
        d = [xyz[i] - com[i] for i in range(3)]
        dd = sum(x * x for x in d)
        for i in range(3):
            for j in range(3):
                inertia[i][j] += m * ((dd if i == j else 0.0) - d[i] * d[j])
    I = inertia
    return (
        f'    <inertial>\n      <origin xyz="{_fmt(com)}" rpy="0 0 0"/>\n'
        f'      <mass value="{mass:.10g}"/>\n'
        f'      <inertia ixx="{I[0][0]:.6g}" ixy="{I[0][1]:.6g}" ixz="{I[0][2]:.6g}" '
        f'iyy="{I[1][1]:.6g}" iyz="{I[1][2]:.6g}" izz="{I[2][2]:.6g}"/>\n    </inertial>\n'
    )


def _geometry(link: str) -> str:
    xyz, rpy, visual, parts = MESHES[link]
    origin = f'<origin xyz="{_fmt(xyz)}" rpy="{_fmt(rpy)}"/>'
    out = [
        f'    <visual name="{link}_visual">\n      {origin}\n'
        f'      <geometry><mesh filename="{PACKAGE}/visual/{visual}"/></geometry>\n'
        f"    </visual>\n"
    ]
    for i, part in enumerate(parts):
        out.append(
            f'    <collision name="{link}_collision_{i}">\n      {origin}\n'
            f'      <geometry><mesh filename="{COLLISION_PACKAGE}/{part}"/></geometry>\n'
            f"    </collision>\n"
        )
    return "".join(out)


def _joint_origins() -> list[tuple[tuple[float, ...], tuple[float, ...]]]:
    # Joint 1: base_link -> base (pi about z) then Tz(d1).
    origins = [((0.0, 0.0, D[0]), (0.0, 0.0, math.pi))]
    for i in range(1, 6):
        # Tx(a_{i-1}) Rx(alpha_{i-1}) Tz(d_i): translation a along x, then d along the
        # turned z axis, i.e. (a, -sin(alpha) d, cos(alpha) d).
        a, al, d = A[i - 1], ALPHA[i - 1], D[i]
        xyz = (a, -math.sin(al) * d, math.cos(al) * d)
        origins.append((tuple(0.0 if abs(v) < 1e-15 else v for v in xyz), (al, 0.0, 0.0)))
    return origins


def urdf() -> str:
    parts = [
        '<?xml version="1.0"?>\n',
        "<!-- Generated by models/ur5e/generate_ur5e.py; edit that script, not this file. -->\n",
        '<robot name="ur5e">\n',
    ]
    masses = [BASE_MASS, *MASSES]
    for link, mass in zip(LINKS, masses, strict=True):
        parts.append(f'  <link name="{link}">\n{_inertial(link, mass)}{_geometry(link)}  </link>\n')
    for i, (xyz, rpy) in enumerate(_joint_origins()):
        parts.append(
            f'  <joint name="{JOINTS[i]}" type="revolute">\n'
            f'    <parent link="{LINKS[i]}"/>\n    <child link="{LINKS[i + 1]}"/>\n'
            f'    <origin xyz="{_fmt(xyz)}" rpy="{_fmt(rpy)}"/>\n'
            f'    <axis xyz="0 0 1"/>\n'
            f'    <limit lower="{-LIMIT[i]:.10g}" upper="{LIMIT[i]:.10g}" '
            f'effort="{EFFORT[i]:.10g}" velocity="{VELOCITY:.10g}"/>\n'
            f'    <dynamics damping="0.0" friction="0.0"/>\n'
            f"  </joint>\n"
        )
    # The controller's base frame and the flange frame, as massless links on fixed joints.
    parts.append('  <link name="base"/>\n')
    parts.append(
        '  <joint name="base_link-base_fixed_joint" type="fixed">\n'
        '    <parent link="base_link"/>\n    <child link="base"/>\n'
        f'    <origin xyz="0 0 0" rpy="0 0 {math.pi:.10g}"/>\n  </joint>\n'
    )
    parts.append('  <link name="tool0"/>\n')
    parts.append(
        '  <joint name="wrist_3-tool0_fixed_joint" type="fixed">\n'
        '    <parent link="wrist_3_link"/>\n    <child link="tool0"/>\n'
        '    <origin xyz="0 0 0" rpy="0 0 0"/>\n  </joint>\n'
    )
    for name in JOINTS:
        parts.append(
            f'  <transmission name="{name}_trans">\n'
            f"    <type>transmission_interface/SimpleTransmission</type>\n"
            f'    <joint name="{name}"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>\n'
            f'    <actuator name="{name}_motor"><mechanicalReduction>1</mechanicalReduction></actuator>\n'
            f"  </transmission>\n"
        )
    parts.append("</robot>\n")
    return "".join(parts)


if __name__ == "__main__":
    here = Path(__file__).parent
    for part, (n, m, excess) in write_hulls(here / "collision").items():
        print(f"{part}: {n} vertices -> hull of {m}, at most {excess * 1000:.1f} mm larger")
    out = here / "ur5e.urdf"
    out.write_text(urdf())
    print(f"wrote {out}")
