"""A loopback RTDE server that ``ur_rtde``'s receive interface can connect to, and a
recording stand-in for ``rtde_control.RTDEControlInterface``.

The emulator speaks RTDE protocol version 2 as Universal Robots publishes it (the
"Real-Time Data Exchange (RTDE) Guide"): every message is a header of uint16 size (header
included) and uint8 type, big-endian, then a payload. It answers

- ``V`` request protocol version (uint16) -> uint8 accepted,
- ``v`` get URControl version -> uint32 major, minor, bugfix, build,
- ``O`` setup outputs (double frequency + comma-separated names) -> uint8 recipe id +
  comma-separated types (``NOT_FOUND`` for a name it does not know),
- ``I`` setup inputs (names) -> uint8 recipe id + types,
- ``S`` start / ``P`` pause -> uint8 accepted,
- ``U`` data packages from the client (input recipes) are recorded,

and after ``S`` streams ``U`` data packages of the output recipe at the requested
frequency (capped at 500 Hz, the e-Series rate).

``RTDEReceiveInterface(hostname)`` in ur_rtde 1.6.5 opens only the RTDE socket, on the
fixed port 30004 (it takes no port argument), so the emulator binds ``(host, 30004)`` on a
loopback alias (any 127.x.y.z reaches loopback on Linux); :func:`free_loopback_host`
picks one nobody is using.

``RTDEControlInterface`` additionally needs the dashboard server (29999: it asks
``PolyscopeVersion``, ``get serial number``, ``is in remote control``, ``stop``), uploads
its URScript over the secondary/real-time interface (30002/30003) and then talks to that
script through RTDE registers. With ``side_ports=True`` the emulator serves those ports
and emulates the script's main loop: input int register 0 carries the command (1 movej,
11 servoj, 16 servo stop, 34 stopj, 35 set_watchdog, 45 move path, 255 stop script),
output int register 0 the handshake (1 ready, 2 done), output int register 2 the async progress; a moveJ path is
read from the ``movej(...)`` lines ur_rtde injects into ``exec_move_path`` of the
re-uploaded script; the RTDE watchdog stops the program when inputs stop arriving. Other
commands are acknowledged and logged as not emulated. So ur_rtde's real
``RTDEControlInterface`` runs twin's executor end to end on loopback.

:class:`RecordingControl` is a lighter stand-in with ``RTDEControlInterface``'s method
signatures that twin uses; it records every call with a timestamp (including calls that
could not be delivered after a dropped link) and makes the emulated arm move.
"""

from __future__ import annotations

import random
import re
import socket
import struct
import threading
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

RTDE_PORT = 30004

# Message types of the RTDE protocol.
REQUEST_PROTOCOL_VERSION = ord("V")
GET_URCONTROL_VERSION = ord("v")
TEXT_MESSAGE = ord("M")
DATA_PACKAGE = ord("U")
CONTROL_PACKAGE_SETUP_OUTPUTS = ord("O")
CONTROL_PACKAGE_SETUP_INPUTS = ord("I")
CONTROL_PACKAGE_START = ord("S")
CONTROL_PACKAGE_PAUSE = ord("P")

# struct formats of the recipe variable types.
TYPE_FORMATS = {
    "BOOL": "?",
    "UINT8": "B",
    "UINT32": "I",
    "UINT64": "Q",
    "INT32": "i",
    "DOUBLE": "d",
    "VECTOR3D": "3d",
    "VECTOR6D": "6d",
    "VECTOR6INT32": "6i",
    "VECTOR6UINT32": "6I",
}

_V6D = (
    "target_q target_qd target_qdd target_current target_moment actual_q actual_qd "
    "actual_current joint_control_output actual_TCP_pose actual_TCP_speed actual_TCP_force "
    "target_TCP_pose target_TCP_speed joint_temperatures actual_joint_voltage ft_raw_wrench "
    "payload_inertia actual_current_window actual_current_as_torque external_force_torque"
).split()
_DOUBLE = (
    "timestamp actual_execution_time speed_scaling target_speed_fraction actual_momentum "
    "actual_main_voltage actual_robot_voltage actual_robot_current standard_analog_input0 "
    "standard_analog_input1 standard_analog_output0 standard_analog_output1 io_current "
    "tool_analog_input0 tool_analog_input1 tool_output_current tool_temperature "
    "tcp_force_scalar payload joint_position_deviation_ratio collision_detection_ratio "
    "speed_slider_fraction standard_analog_output_0 standard_analog_output_1"
).split()
_UINT32 = (
    "runtime_state robot_status_bits safety_status_bits analog_io_types tool_mode "
    "tool_analog_input_types output_bit_registers0_to_31 output_bit_registers32_to_63 "
    "input_bit_registers0_to_31 input_bit_registers32_to_63 script_control_line "
    "euromap67_input_bits euromap67_output_bits speed_slider_mask"
).split()
_UINT8 = (
    "standard_digital_output_mask standard_digital_output configurable_digital_output_mask "
    "configurable_digital_output tool_digital_output_mask tool_digital_output "
    "standard_analog_output_mask standard_analog_output_type tool_output_mode "
    "tool_digital_output0_mode tool_digital_output1_mode"
).split()
VARIABLE_TYPES: dict[str, str] = {
    **{n: "VECTOR6D" for n in _V6D},
    **{n: "DOUBLE" for n in _DOUBLE},
    **{n: "UINT32" for n in _UINT32},
    **{n: "UINT8" for n in _UINT8},
    "actual_digital_input_bits": "UINT64",
    "actual_digital_output_bits": "UINT64",
    "robot_mode": "INT32",
    "safety_mode": "INT32",
    "safety_status": "INT32",
    "tool_output_voltage": "INT32",
    "time_scale_source": "INT32",
    "joint_mode": "VECTOR6INT32",
    "actual_tool_accelerometer": "VECTOR3D",
    "payload_cog": "VECTOR3D",
    "elbow_position": "VECTOR3D",
    "elbow_velocity": "VECTOR3D",
}
for _i in range(48):
    for _io in ("input", "output"):
        VARIABLE_TYPES[f"{_io}_int_register_{_i}"] = "INT32"
        VARIABLE_TYPES[f"{_io}_double_register_{_i}"] = "DOUBLE"
for _i in range(64, 128):
    VARIABLE_TYPES[f"input_bit_register_{_i}"] = "BOOL"
    VARIABLE_TYPES[f"output_bit_register_{_i}"] = "BOOL"

# Robot mode RUNNING, safety mode NORMAL / PROTECTIVE_STOP, runtime state PLAYING.
ROBOT_MODE_RUNNING = 7
SAFETY_MODE_NORMAL = 1
SAFETY_MODE_PROTECTIVE_STOP = 3
RUNTIME_STATE_PLAYING = 2
RUNTIME_STATE_STOPPED = 1
# safety_status_bits: bit 0 normal mode, bit 2 protective stopped.
SAFETY_BIT_NORMAL = 1 << 0
SAFETY_BIT_PROTECTIVE_STOP = 1 << 2
# robot_status_bits: bit 0 power on, bit 1 program running.
ROBOT_STATUS_POWER_ON = 1 << 0
ROBOT_STATUS_PROGRAM_RUNNING = 1 << 1
DASHBOARD_PORT = 29999
# Command codes of ur_rtde 1.6's control script (input int register 0).
CMD_MOVEJ = 1
CMD_SERVOJ = 11
CMD_SERVO_STOP = 16
CMD_STOPJ = 34
CMD_SET_WATCHDOG = 35
CMD_MOVE_PATH = 45
CMD_STOP_SCRIPT = 255
_MOVEJ = re.compile(r"movej\(\[([^\]]*)\]\s*,\s*a\s*=\s*([-+0-9.eE]+)\s*,\s*v\s*=\s*([-+0-9.eE]+)")


def free_loopback_host(port: int = RTDE_PORT) -> str:
    """A 127.x.y.z address on which ``port`` can be bound now."""
    rng = random.Random()
    for _ in range(200):
        host = f"127.{rng.randint(1, 254)}.{rng.randint(0, 254)}.{rng.randint(1, 254)}"
        with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
            try:
                s.bind((host, port))
            except OSError:
                continue
            return host
    raise RuntimeError(f"no free loopback address for port {port}")


def _pack(type_name: str, value: Any) -> bytes:
    fmt = ">" + TYPE_FORMATS[type_name]
    if type_name.startswith("VECTOR"):
        return struct.pack(fmt, *value)
    return struct.pack(fmt, value)


@dataclass
class _Recipe:
    id: int
    names: list[str]
    types: list[str]
    frequency: float = 125.0


@dataclass
class ReceivedMessage:
    """A message the emulator received from a client."""

    # time.monotonic() when it arrived.
    t: float
    # The RTDE message type as a character ("V", "v", "O", "I", "S", "P", "U").
    type: str
    # The decoded payload (names for setup, values for data packages).
    payload: Any = None


@dataclass
class _Motion:
    # Waypoints (N x 6) still to reach, and the joint speed to do it at (rad/s).
    waypoints: list[np.ndarray] = field(default_factory=list)
    speed: float = 1.0


class _EmulatorCore:
    """The emulated controller itself; runs inside the emulator's own process."""

    def __init__(
        self,
        host: str | None = None,
        *,
        port: int = RTDE_PORT,
        q0: np.ndarray | list[float] | None = None,
        controller_version: tuple[int, int, int, int] = (5, 15, 0, 0),
        max_frequency: float = 500.0,
        side_ports: bool = False,
    ) -> None:
        self.host = host or free_loopback_host(port)
        self.port = port
        self.controller_version = controller_version
        self.max_frequency = max_frequency
        self.received: list[ReceivedMessage] = []
        self._lock = threading.Lock()
        self._q = np.array(q0 if q0 is not None else [0.0, -1.57, 1.57, -1.57, -1.57, 0.0])
        self._qd = np.zeros(6)
        self._motion = _Motion()
        self._safety_mode = SAFETY_MODE_NORMAL
        self._t0 = time.monotonic()
        self._stop = threading.Event()
        self._clients: list[socket.socket] = []
        self._threads: list[threading.Thread] = []
        self._server: socket.socket | None = None
        self._accepting = True
        # Dashboard and script ports (29999, 30002, 30003): sockets, uploaded scripts.
        self.side_ports = side_ports
        self._side_servers: list[socket.socket] = []
        self.scripts: list[str] = []
        self.dashboard_commands: list[str] = []
        self._program_running = False
        self._out_int = [0] * 48
        # ur_rtde's control script, emulated: input registers, the command handshake.
        self._in_int = [0] * 48
        self._in_double = [0.0] * 48
        self._executing = False
        self._pending_done = False
        self._async_running = False
        self._op_id = 0
        self._wr_count = 0
        self._script_path: list[tuple[list[float], float]] = []
        self.commands: list[tuple[float, int, str]] = []
        # The RTDE input watchdog (setWatchdog): minimum input rate, last input time.
        self._watchdog_hz = 0.0
        self._last_input = time.monotonic()

    # -- lifecycle -------------------------------------------------------------------

    def start(self) -> None:
        """Bind and start accepting connections."""
        srv = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        srv.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        srv.bind((self.host, self.port))
        srv.listen(4)
        srv.settimeout(0.1)
        self._server = srv
        self._spawn(self._accept_loop)
        self._spawn(self._motion_loop)
        if self.side_ports:
            for side_port, handler in (
                (DASHBOARD_PORT, self._serve_dashboard),
                (30002, self._serve_script),
                (30003, self._serve_script),
            ):
                side = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
                side.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
                side.bind((self.host, side_port))
                side.listen(4)
                side.settimeout(0.1)
                self._side_servers.append(side)
                self._spawn(self._accept_side, side, handler)

    def stop(self) -> None:
        """Close every connection and the listening socket."""
        self._stop.set()
        self.drop_connections(refuse_new=True)
        for t in self._threads:
            t.join(timeout=2.0)

    def _spawn(self, fn: Any, *args: Any) -> None:
        t = threading.Thread(target=fn, args=args, daemon=True)
        t.start()
        self._threads.append(t)

    # -- what tests drive ----------------------------------------------------------------

    def q(self) -> np.ndarray:
        """The emulated arm's actual joint positions."""
        with self._lock:
            return self._q.copy()

    def set_q(self, q: np.ndarray | list[float]) -> None:
        """Teleport the emulated arm (e.g. to a configuration a test needs)."""
        with self._lock:
            self._q = np.asarray(q, dtype=float).copy()
            self._motion = _Motion()

    def command_path(self, waypoints: list[np.ndarray], *, speed: float) -> None:
        """Make the arm move through ``waypoints`` at ``speed`` rad/s (leading axis)."""
        with self._lock:
            self._motion = _Motion(
                waypoints=[np.asarray(w, dtype=float) for w in waypoints], speed=speed
            )

    def halt(self) -> None:
        """Stop the arm where it is (what stopJ does, without deceleration)."""
        with self._lock:
            self._motion = _Motion()
            self._qd = np.zeros(6)

    def moving(self) -> bool:
        with self._lock:
            return bool(self._motion.waypoints)

    def protective_stop(self) -> None:
        """Enter protective stop: the arm halts and safety_mode reports it."""
        self.halt()
        with self._lock:
            self._safety_mode = SAFETY_MODE_PROTECTIVE_STOP

    def drop_connections(self, *, refuse_new: bool = True) -> None:
        """Close every client socket (a pulled cable); optionally stop listening too."""
        with self._lock:
            clients, self._clients = self._clients, []
            if refuse_new:
                self._accepting = False
        for c in clients:
            try:
                c.shutdown(socket.SHUT_RDWR)
            except OSError:
                pass
            c.close()
        if refuse_new:
            for side in self._side_servers:
                side.close()
            self._side_servers = []
        if refuse_new and self._server is not None:
            self._server.close()
            self._server = None
        # The arm is not halted here: on a real controller a move in progress goes on
        # unless the RTDE watchdog (setWatchdog) stops the program.

    def link_up(self) -> bool:
        """Whether the emulated controller is reachable (False after drop_connections)."""
        return self._accepting

    def messages(self) -> list[ReceivedMessage]:
        """Every message received so far."""
        return list(self.received)

    # -- internals -----------------------------------------------------------------------

    def _accept_loop(self) -> None:
        while not self._stop.is_set() and self._accepting:
            srv = self._server
            if srv is None:
                return
            try:
                conn, _ = srv.accept()
            except TimeoutError:
                continue
            except OSError:
                return
            conn.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            with self._lock:
                self._clients.append(conn)
            self._spawn(self._serve, conn)

    def _motion_loop(self) -> None:
        dt = 0.002
        while not self._stop.is_set():
            with self._lock:
                self._check_watchdog()
                m = self._motion
                if m.waypoints:
                    step = m.speed * dt
                    delta = m.waypoints[0] - self._q
                    dist = float(np.max(np.abs(delta)))
                    if dist <= step:
                        self._q = m.waypoints.pop(0).copy()
                        self._qd = np.zeros(6)
                        if not m.waypoints:
                            self._motion_finished()
                    else:
                        move = delta * (step / dist)
                        self._q = self._q + move
                        self._qd = move / dt
            time.sleep(dt)

    def _accept_side(self, srv: socket.socket, handler: Any) -> None:
        while not self._stop.is_set() and self._accepting:
            try:
                conn, _ = srv.accept()
            except TimeoutError:
                continue
            except OSError:
                return
            with self._lock:
                self._clients.append(conn)
            self._spawn(handler, conn)

    def _serve_dashboard(self, conn: socket.socket) -> None:
        """The dashboard server's text protocol: one command per line, one reply line."""
        replies = {
            "is in remote control": "true",
            "polyscopeversion": "URSoftware 5.15.0.0 (emulated)",
            "robotmode": "Robotmode: RUNNING",
            "safetystatus": "Safetystatus: NORMAL",
            "stop": "Stopped",
            "play": "Starting program",
            "quit": "Disconnected",
            "close popup": "closing popup",
            "get serial number": "20235500001",
            "get robot model": "UR5",
            "running": "Program running: false",
            "is program saved": "true",
            "power on": "Powering on",
            "brake release": "Brake releasing",
            "unlock protective stop": "Protective stop releasing",
            "close safety popup": "closing safety popup",
        }
        try:
            conn.sendall(b"Connected: Universal Robots Dashboard Server\n")
            buf = b""
            while not self._stop.is_set():
                chunk = conn.recv(1024)
                if not chunk:
                    break
                buf += chunk
                while b"\n" in buf:
                    line, buf = buf.split(b"\n", 1)
                    cmd = line.decode(errors="replace").strip()
                    self.dashboard_commands.append(cmd)
                    if cmd.lower() == "programstate":
                        reply = (
                            "PLAYING rtde_control" if self._program_running else "STOPPED <unnamed>"
                        )
                    else:
                        reply = replies.get(cmd.lower(), f"could not understand: '{cmd}'")
                    if cmd.lower() == "stop":
                        self._program_running = False
                    conn.sendall(reply.encode() + b"\n")
        except OSError:
            pass
        finally:
            conn.close()

    def _serve_script(self, conn: socket.socket) -> None:
        """The secondary/real-time interface: record uploaded URScript."""
        try:
            conn.settimeout(0.05)
            buf = b""
            while not self._stop.is_set():
                try:
                    chunk = conn.recv(65536)
                except TimeoutError:
                    if buf:
                        self._script_received(buf.decode(errors="replace"))
                        buf = b""
                    continue
                if not chunk:
                    break
                buf += chunk
            if buf:
                self._script_received(buf.decode(errors="replace"))
        except OSError:
            pass
        finally:
            conn.close()

    def _script_received(self, text: str) -> None:
        with self._lock:
            self.scripts.append(text)
            if "def rtde_control" in text:
                # ur_rtde's control script: it starts, and reports itself ready.
                body = text.split("def exec_move_path():", 1)
                path_text = body[1].split("\n    end", 1)[0] if len(body) > 1 else ""
                self._script_path = [
                    ([float(v) for v in m.group(1).split(",")], float(m.group(3)))
                    for m in _MOVEJ.finditer(path_text)
                ]
                self._program_running = True
                self._executing = False
                self._pending_done = False
                self._watchdog_hz = 0.0  # a new program: its watchdog is not set yet
                self._out_int[0] = 1
                self._write_async(-1)

    def _write_async(self, value: int) -> None:
        # The control script's async progress register (output int 2): bits 24-30
        # operation id, 16-23 write count, bit 15 running, 0-14 progress.
        self._wr_count = (self._wr_count + 1) % 128
        if value == 0:
            self._op_id = (self._op_id + 1) % 128
        reg = self._wr_count * 65536 + self._op_id * 16777216
        if value >= 0:
            reg += min(value, 32767) + 32768
        self._async_running = value >= 0
        self._out_int[2] = reg

    def _on_inputs(self, values: dict[str, Any]) -> None:
        """An input data package: update the registers, then run the script's main loop."""
        with self._lock:
            self._last_input = time.monotonic()
            for name, v in values.items():
                if name.startswith("input_int_register_"):
                    self._in_int[int(name.rsplit("_", 1)[1])] = int(v)
                elif name.startswith("input_double_register_"):
                    self._in_double[int(name.rsplit("_", 1)[1])] = float(v)
            if not self._program_running or self._pending_done:
                return  # no script, or a synchronous move is still blocking its loop
            cmd = self._in_int[0]
            if cmd == CMD_SERVOJ:
                # A real-time command: every package carries the next target, and the
                # script signals ready at once (servoj tracks it; emulated exactly).
                target = np.array(self._in_double[0:6])
                self.commands.append((time.monotonic(), cmd, "servoj"))
                self._qd = (target - self._q) / 0.002
                self._q = target
                self._motion = _Motion()
                self._executing = False
                self._out_int[0] = 1
                return
            if cmd == 0:
                self._executing = False
                self._out_int[0] = 1
            elif not self._executing:
                self._executing = True
                self._process(cmd)

    def _process(self, cmd: int) -> None:
        d, asynchronous = self._in_double, self._in_int[1] == 1
        if cmd in (CMD_MOVEJ, CMD_MOVE_PATH):
            if cmd == CMD_MOVEJ:
                path, speed, what = [np.array(d[0:6])], d[6], "movej"
            else:
                path = [np.array(q) for q, _ in self._script_path]
                speed = self._script_path[0][1] if self._script_path else 1.05
                what = "move_path"
            self.commands.append((time.monotonic(), cmd, what))
            self._motion = _Motion(waypoints=path, speed=speed)
            if asynchronous:
                self._write_async(0)
                self._out_int[0] = 2
            else:
                self._pending_done = True
        elif cmd == CMD_SERVO_STOP:
            self.commands.append((time.monotonic(), cmd, "servo_stop"))
            self._motion = _Motion()
            self._qd = np.zeros(6)
            self._out_int[0] = 2
        elif cmd == CMD_STOPJ:
            self.commands.append((time.monotonic(), cmd, "stopj"))
            self._motion = _Motion()
            self._qd = np.zeros(6)
            if self._async_running:
                self._write_async(-1)
            self._out_int[0] = 2
        elif cmd == CMD_SET_WATCHDOG:
            self.commands.append((time.monotonic(), cmd, "set_watchdog"))
            self._watchdog_hz = float(d[0])
            self._out_int[0] = 2
        elif cmd == CMD_STOP_SCRIPT:
            self.commands.append((time.monotonic(), cmd, "stop script"))
            self._motion = _Motion()
            self._program_running = False
        else:
            self.commands.append((time.monotonic(), cmd, "not emulated"))
            self._out_int[0] = 2

    def _check_watchdog(self) -> None:
        # The controller's rtde_set_watchdog(..., "stop"): inputs stopped arriving, so the
        # program is stopped and the arm halts where it is.
        hz = self._watchdog_hz
        if hz > 0 and self._program_running and time.monotonic() - self._last_input > 1.0 / hz:
            self.commands.append((time.monotonic(), 0, "watchdog stop"))
            self._motion = _Motion()
            self._qd = np.zeros(6)
            self._program_running = False
            self._watchdog_hz = 0.0

    def set_watchdog(self, hz: float) -> None:
        """Arm the input watchdog (what the control script's set_watchdog does)."""
        with self._lock:
            self._watchdog_hz = float(hz)
            self._last_input = time.monotonic()
            self._program_running = True

    def kick(self) -> None:
        """An input arrived (what kickWatchdog sends)."""
        with self._lock:
            self._last_input = time.monotonic()

    def _motion_finished(self) -> None:
        if self._pending_done:
            self._pending_done = False
            self._out_int[0] = 2
        if self._async_running:
            self._write_async(-1)

    def script_commands(self) -> list[tuple[float, int, str]]:
        return list(self.commands)

    def uploaded_scripts(self) -> list[str]:
        return list(self.scripts)

    def dashboard_log(self) -> list[str]:
        return list(self.dashboard_commands)

    def _record(self, type_code: int, payload: Any = None) -> None:
        self.received.append(ReceivedMessage(time.monotonic(), chr(type_code), payload))

    def _serve(self, conn: socket.socket) -> None:
        recipes_out: list[_Recipe] = []
        recipes_in: dict[int, _Recipe] = {}
        streamer: threading.Event | None = None
        try:
            while not self._stop.is_set():
                header = _read_exact(conn, 3)
                if header is None:
                    break
                size, mtype = struct.unpack(">HB", header)
                body = _read_exact(conn, size - 3) if size > 3 else b""
                if body is None:
                    break
                if mtype == REQUEST_PROTOCOL_VERSION:
                    (version,) = struct.unpack(">H", body[:2])
                    self._record(mtype, version)
                    _send(conn, mtype, struct.pack(">B", 1 if version in (1, 2) else 0))
                elif mtype == GET_URCONTROL_VERSION:
                    self._record(mtype)
                    _send(conn, mtype, struct.pack(">IIII", *self.controller_version))
                elif mtype == CONTROL_PACKAGE_SETUP_OUTPUTS:
                    (freq,) = struct.unpack(">d", body[:8])
                    names = [n for n in body[8:].decode().split(",") if n]
                    types = [VARIABLE_TYPES.get(n, "NOT_FOUND") for n in names]
                    self._record(mtype, names)
                    rid = len(recipes_out) + 1
                    bad = "NOT_FOUND" in types
                    if not bad:
                        recipes_out.append(_Recipe(rid, names, types, freq))
                    _send(
                        conn, mtype, struct.pack(">B", 0 if bad else rid) + ",".join(types).encode()
                    )
                elif mtype == CONTROL_PACKAGE_SETUP_INPUTS:
                    names = [n for n in body.decode().split(",") if n]
                    types = [VARIABLE_TYPES.get(n, "NOT_FOUND") for n in names]
                    self._record(mtype, names)
                    rid = len(recipes_in) + 1
                    bad = "NOT_FOUND" in types
                    if not bad:
                        recipes_in[rid] = _Recipe(rid, names, types)
                    _send(
                        conn, mtype, struct.pack(">B", 0 if bad else rid) + ",".join(types).encode()
                    )
                elif mtype == CONTROL_PACKAGE_START:
                    self._record(mtype)
                    _send(conn, mtype, struct.pack(">B", 1))
                    if recipes_out and streamer is None:
                        streamer = threading.Event()
                        self._spawn(self._stream, conn, recipes_out[-1], streamer)
                elif mtype == CONTROL_PACKAGE_PAUSE:
                    self._record(mtype)
                    if streamer is not None:
                        streamer.set()
                        streamer = None
                    _send(conn, mtype, struct.pack(">B", 1))
                elif mtype == DATA_PACKAGE:
                    rid = body[0]
                    recipe = recipes_in.get(rid)
                    values = _unpack_values(recipe, body[1:]) if recipe else body[1:]
                    self._record(mtype, values)
                    if recipe is not None:
                        self._on_inputs(values)
                elif mtype == TEXT_MESSAGE:
                    self._record(mtype, body)
                else:
                    self._record(mtype, body)
        finally:
            if streamer is not None:
                streamer.set()
            with self._lock:
                if conn in self._clients:
                    self._clients.remove(conn)
            conn.close()

    def _values(self) -> dict[str, Any]:
        with self._lock:
            q = self._q.copy()
            qd = self._qd.copy()
            safety = self._safety_mode
        stopped = safety == SAFETY_MODE_PROTECTIVE_STOP
        return {
            "timestamp": time.monotonic() - self._t0,
            "actual_q": q,
            "target_q": q,
            "actual_qd": qd,
            "target_qd": qd,
            "robot_mode": ROBOT_MODE_RUNNING,
            "safety_mode": safety,
            "safety_status": safety,
            "safety_status_bits": SAFETY_BIT_PROTECTIVE_STOP if stopped else SAFETY_BIT_NORMAL,
            "robot_status_bits": ROBOT_STATUS_POWER_ON
            | (ROBOT_STATUS_PROGRAM_RUNNING if self._program_running else 0),
            **{f"output_int_register_{i}": v for i, v in enumerate(self._out_int)},
            "runtime_state": RUNTIME_STATE_PLAYING
            if self._program_running
            else RUNTIME_STATE_STOPPED,
            "joint_mode": [253] * 6,
            "speed_scaling": 1.0,
            "target_speed_fraction": 1.0,
            "joint_temperatures": [30.0] * 6,
            "actual_main_voltage": 48.0,
            "actual_robot_voltage": 48.0,
            "actual_joint_voltage": [48.0] * 6,
        }

    def _stream(self, conn: socket.socket, recipe: _Recipe, done: threading.Event) -> None:
        period = 1.0 / max(1.0, min(recipe.frequency, self.max_frequency))
        next_t = time.monotonic()
        while not done.is_set() and not self._stop.is_set():
            values = self._values()
            parts = [struct.pack(">B", recipe.id)]
            for name, type_name in zip(recipe.names, recipe.types, strict=True):
                parts.append(_pack(type_name, values.get(name, _zero(type_name))))
            try:
                _send(conn, DATA_PACKAGE, b"".join(parts))
            except OSError:
                return
            next_t += period
            time.sleep(max(0.0, next_t - time.monotonic()))


def _zero(type_name: str) -> Any:
    if type_name.startswith("VECTOR"):
        return [0] * int(TYPE_FORMATS[type_name][0])
    return False if type_name == "BOOL" else 0


def _unpack_values(recipe: _Recipe, data: bytes) -> dict[str, Any]:
    out: dict[str, Any] = {}
    offset = 0
    for name, type_name in zip(recipe.names, recipe.types, strict=True):
        fmt = ">" + TYPE_FORMATS[type_name]
        size = struct.calcsize(fmt)
        vals = struct.unpack(fmt, data[offset : offset + size])
        out[name] = list(vals) if type_name.startswith("VECTOR") else vals[0]
        offset += size
    return out


def _send(conn: socket.socket, mtype: int, payload: bytes) -> None:
    conn.sendall(struct.pack(">HB", len(payload) + 3, mtype) + payload)


def _read_exact(conn: socket.socket, n: int) -> bytes | None:
    buf = b""
    while len(buf) < n:
        try:
            chunk = conn.recv(n - len(buf))
        except OSError:
            return None
        if not chunk:
            return None
        buf += chunk
    return buf


def _emulator_main(conn: Any, kwargs: dict[str, Any]) -> None:
    """The emulator process: serve RTDE, and run the parent's commands from ``conn``."""
    core = _EmulatorCore(**kwargs)
    try:
        core.start()
    except OSError as e:
        conn.send(("error", f"{type(e).__name__}: {e}"))
        return
    conn.send(("ready", core.host))
    try:
        while True:
            try:
                name, args, kw = conn.recv()
            except EOFError:
                break
            if name == "shutdown":
                conn.send(("ok", None))
                break
            try:
                conn.send(("ok", getattr(core, name)(*args, **kw)))
            except Exception as e:  # noqa: BLE001 - reported to the parent
                conn.send(("error", f"{type(e).__name__}: {e}"))
    finally:
        core.stop()


class RTDEEmulator:
    """An emulated UR controller's RTDE interface on a loopback address.

    It runs in a process of its own because ``ur_rtde``'s Python bindings hold the GIL
    while they wait for the controller (the constructor blocks until the handshake is
    answered), so a server in a thread of the same process could never answer.

    Use as a context manager; ``host`` is the address to give ``ur_rtde``. The arm's
    ``actual_q`` moves toward the waypoints given to :meth:`command_path` at the
    commanded joint speed (leading axis).
    """

    def __init__(
        self,
        host: str | None = None,
        *,
        port: int = RTDE_PORT,
        q0: np.ndarray | list[float] | None = None,
        controller_version: tuple[int, int, int, int] = (5, 15, 0, 0),
        max_frequency: float = 500.0,
        side_ports: bool = False,
    ) -> None:
        self.host = host or free_loopback_host(port)
        self.port = port
        self._kwargs = dict(
            host=self.host,
            port=port,
            q0=None if q0 is None else [float(v) for v in q0],
            controller_version=controller_version,
            max_frequency=max_frequency,
            side_ports=side_ports,
        )
        self._proc: Any = None
        self._conn: Any = None
        self._lock = threading.Lock()

    def start(self) -> RTDEEmulator:
        """Start the emulator process; returns once it accepts connections."""
        import multiprocessing as mp

        ctx = mp.get_context("spawn")
        parent, child = ctx.Pipe()
        self._proc = ctx.Process(target=_emulator_main, args=(child, self._kwargs), daemon=True)
        self._proc.start()
        self._conn = parent
        if not parent.poll(20.0):
            self.stop()
            raise RuntimeError("RTDE emulator did not start within 20 s")
        status, detail = parent.recv()
        if status != "ready":
            self.stop()
            raise RuntimeError(f"RTDE emulator could not start: {detail}")
        return self

    def stop(self) -> None:
        """Close every connection and end the emulator process."""
        if self._proc is None:
            return
        try:
            self._call("shutdown")
        except (OSError, EOFError, RuntimeError):
            pass
        self._proc.join(timeout=3.0)
        if self._proc.is_alive():
            self._proc.terminate()
            self._proc.join(timeout=2.0)
        self._proc = None

    def __enter__(self) -> RTDEEmulator:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def _call(self, name: str, *args: Any, **kw: Any) -> Any:
        with self._lock:
            self._conn.send((name, args, kw))
            status, value = self._conn.recv()
        if status != "ok":
            raise RuntimeError(f"RTDE emulator: {value}")
        return value

    @property
    def q(self) -> np.ndarray:
        """The emulated arm's actual joint positions."""
        return self._call("q")

    def set_q(self, q: np.ndarray | list[float]) -> None:
        """Teleport the emulated arm (e.g. to a configuration a test needs)."""
        self._call("set_q", [float(v) for v in q])

    def command_path(
        self, waypoints: list[np.ndarray] | list[list[float]], *, speed: float
    ) -> None:
        """Make the arm move through ``waypoints`` at ``speed`` rad/s (leading axis)."""
        self._call("command_path", [[float(v) for v in w] for w in waypoints], speed=speed)

    def halt(self) -> None:
        """Stop the arm where it is."""
        self._call("halt")

    @property
    def moving(self) -> bool:
        """Whether the arm still has waypoints to reach."""
        return self._call("moving")

    def protective_stop(self) -> None:
        """Enter protective stop: the arm halts and safety_mode / safety bits report it."""
        self._call("protective_stop")

    def drop_connections(self, *, refuse_new: bool = True) -> None:
        """Close every client socket (a pulled cable); by default stop listening too."""
        self._call("drop_connections", refuse_new=refuse_new)

    def set_watchdog(self, hz: float) -> None:
        """Arm the input watchdog: no input for 1/hz s stops the program and the arm."""
        self._call("set_watchdog", hz)

    def kick(self) -> None:
        """Count as an input arriving (resets the watchdog)."""
        self._call("kick")

    @property
    def script_commands(self) -> list[tuple[float, int, str]]:
        """Commands the emulated control script ran: (time, code, name)."""
        return self._call("script_commands")

    @property
    def scripts(self) -> list[str]:
        """URScript programs uploaded to the script ports (with side_ports=True)."""
        return self._call("uploaded_scripts")

    @property
    def dashboard_commands(self) -> list[str]:
        """Dashboard commands received (with side_ports=True)."""
        return self._call("dashboard_log")

    @property
    def link_up(self) -> bool:
        """Whether the emulated controller is reachable (False after drop_connections)."""
        return self._call("link_up")

    @property
    def received(self) -> list[ReceivedMessage]:
        """Every message received from clients so far."""
        return self._call("messages")

    def messages(self, type_char: str) -> list[ReceivedMessage]:
        """The received messages of one type ("V", "v", "O", "I", "S", "P", "U")."""
        return [m for m in self.received if m.type == type_char]


@dataclass(frozen=True)
class ControlCall:
    """One call made on a :class:`RecordingControl`."""

    # time.monotonic() of the call.
    t: float
    # Method name ("moveJ", "stopJ", ...).
    name: str
    # Positional arguments as given (lists of floats for paths).
    args: tuple
    # Whether the call reached the controller (False: the link was down).
    delivered: bool


class RecordingControl:
    """Stands in for ``rtde_control.RTDEControlInterface`` against an :class:`RTDEEmulator`.

    The methods twin's executor uses, with ur_rtde 1.6.5's signatures: ``moveJ(path,
    asynchronous=False)`` / ``moveJ(q, speed=1.05, acceleration=1.4, asynchronous=False)``,
    ``servoJ(q, speed, acceleration, time, lookahead_time, gain)``, ``stopJ(a=2.0,
    asynchronous=False)``, ``stopScript()``, ``isConnected()``, ``isProgramRunning()``,
    ``isSteady()``, ``getAsyncOperationProgress()``, ``disconnect()``. Every call is
    recorded in ``calls``; motion calls make the emulated arm move. Once the emulator's link
    is down, calls are still recorded (``delivered=False``) and raise RuntimeError as
    ur_rtde does when its script connection is gone.
    """

    def __init__(self, emulator: RTDEEmulator) -> None:
        self.emulator = emulator
        self.calls: list[ControlCall] = []
        self._script_running = True

    def _record(self, name: str, *args: Any) -> bool:
        up = self.emulator.link_up
        self.calls.append(ControlCall(time.monotonic(), name, args, up))
        return up

    def _require(self, name: str, *args: Any) -> None:
        if not self._record(name, *args):
            raise RuntimeError("RTDE control script is not running!")

    def moveJ(self, path_or_q: list, *args: Any, **kwargs: Any) -> bool:  # noqa: N802
        """ur_rtde's two overloads: ``moveJ(path, asynchronous=False)`` and
        ``moveJ(q, speed=1.05, acceleration=1.4, asynchronous=False)``."""
        is_path = bool(path_or_q) and isinstance(path_or_q[0], (list, tuple, np.ndarray))
        if is_path:
            (asynchronous,) = _bind(args, kwargs, ("asynchronous",), (False,))
            rows = [list(map(float, r)) for r in path_or_q]
            self._require("moveJ", rows, asynchronous)
            # The emulator moves each leg at its row's speed; a path uses the first row's.
            self.emulator.command_path(
                [r[:6] for r in rows], speed=rows[0][6] if len(rows[0]) > 6 else 1.05
            )
        else:
            speed, acceleration, asynchronous = _bind(
                args, kwargs, ("speed", "acceleration", "asynchronous"), (1.05, 1.4, False)
            )
            q = [float(v) for v in path_or_q]
            self._require("moveJ", q, speed, acceleration, asynchronous)
            self.emulator.command_path([q], speed=speed)
        if not asynchronous:
            while self.emulator.moving:
                time.sleep(0.005)
        return True

    def servoJ(
        self,
        q: list[float],
        speed: float,
        acceleration: float,
        time_s: float,
        lookahead_time: float,
        gain: float,
    ) -> bool:  # noqa: N802
        self._require(
            "servoJ", list(map(float, q)), speed, acceleration, time_s, lookahead_time, gain
        )
        self.emulator.set_q(q)
        return True

    def servoStop(self, a: float = 10.0) -> None:  # noqa: N802
        self._require("servoStop", a)

    def stopJ(self, a: float = 2.0, asynchronous: bool = False) -> None:  # noqa: N802
        self._require("stopJ", a, asynchronous)
        self.emulator.halt()

    def setWatchdog(self, min_frequency: float = 10.0) -> bool:  # noqa: N802
        self._require("setWatchdog", min_frequency)
        self.emulator.set_watchdog(min_frequency)
        return True

    def kickWatchdog(self) -> bool:  # noqa: N802
        # Not recorded: it is sent every few milliseconds.
        if not self.emulator.link_up:
            raise RuntimeError("RTDE control script is not running!")
        self.emulator.kick()
        return True

    def stopScript(self) -> None:  # noqa: N802
        self._require("stopScript")
        self._script_running = False

    def isConnected(self) -> bool:  # noqa: N802
        return self.emulator.link_up

    def isProgramRunning(self) -> bool:  # noqa: N802
        return self._script_running and self.emulator.link_up

    def isSteady(self) -> bool:  # noqa: N802
        return not self.emulator.moving

    def getAsyncOperationProgress(self) -> int:  # noqa: N802
        return 0 if self.emulator.moving else -1

    def disconnect(self) -> None:
        self._record("disconnect")

    def sent(self, name: str | None = None) -> list[ControlCall]:
        """The recorded calls (of one method when ``name`` is given)."""
        return [c for c in self.calls if name is None or c.name == name]


def _bind(args: tuple, kwargs: dict, names: tuple[str, ...], defaults: tuple) -> list:
    """Positional + keyword arguments onto ``names`` (as pybind11 overloads bind them)."""
    if len(args) > len(names):
        raise TypeError(f"too many arguments: {args}")
    values = list(args) + list(defaults[len(args) :])
    for k, v in kwargs.items():
        if k not in names:
            raise TypeError(f"unexpected keyword argument {k!r}")
        values[names.index(k)] = v
    return values
