"""The robot library: ``robots/*.toml`` -> :class:`app.robot.Robot`, validated.

One loader for every robot.  Each problem in a file raises one
:class:`RobotFileError` whose message names the file, the joint (1-based, as
in the textbooks) and the field, e.g.
``robots/NS.toml: joint 3, link.mass: must be >= 0, got -2.0``.
"""

from __future__ import annotations

import os
import tomllib
from pathlib import Path

import numpy as np

from app.robot import DEFAULT_GRAVITY, Classification, Friction, Joint, Link, Motor, Primitive, Robot
from app.robot_fields import RobotFileError, Where, check_keys, need, number, vector

LIBRARY_ORDER = ("SS", "SC", "SN", "CS", "CC", "CR", "NS", "NN", "NR", "RC", "RN", "RR", "RS", "SR", "CN", "NC")

TOP_KEYS = {"name", "title", "convention", "gravity", "poses", "joints", "tool", "classification", "source", "description"}
JOINT_KEYS = {"type", "alpha", "a", "d", "theta", "limits", "link", "motor", "friction", "name"}
LINK_KEYS = {"mass", "com", "inertia", "shape", "lumped"}
INERTIA_KEYS = ("xx", "yy", "zz", "xy", "xz", "yz")
SHAPE_KEYS = {
    "box": {"kind", "size", "center", "density", "color"},
    "cylinder": {"kind", "radius", "inner_radius", "from", "to", "density", "color"},
    "sphere": {"kind", "radius", "center", "density", "color"},
}


def library_dir() -> Path:
    """The folder of library robot files (``$ROBODYN_ROBOTS`` overrides)."""
    env = os.environ.get("ROBODYN_ROBOTS")
    return Path(env) if env else Path(__file__).resolve().parent.parent / "robots"


def robot_names() -> list[str]:
    """Library robot names in a stable order: the sixteen codes first, then the rest by name."""
    stems = {p.stem for p in library_dir().glob("*.toml")}
    first = [c for c in LIBRARY_ORDER if c in stems]
    return first + sorted(stems - set(first), key=str.lower)


def resolve(name_or_path: str | os.PathLike) -> Path:
    """Path of a robot given by library name (case-insensitive) or by file path."""
    text = str(name_or_path)
    path = Path(text)
    if text.endswith(".toml") or path.is_file():
        if not path.is_file():
            raise RobotFileError(f"{text}: no such robot file")
        return path
    for candidate in library_dir().glob("*.toml"):
        if candidate.stem.lower() == text.lower():
            return candidate
    raise RobotFileError(f"unknown robot {text!r}; the library has: {', '.join(robot_names())}")


_CACHE: dict[tuple[str, int, int], Robot] = {}


def load_robot(name_or_path: str | os.PathLike) -> Robot:
    """Load and validate a robot by library name or ``.toml`` path.

    Robots are immutable, so a file that has not changed (same path, size and
    modification time) is parsed once and shared.  Raises RobotFileError (one
    message: file, joint, field) on any problem.
    """
    path = resolve(name_or_path)
    try:
        stat = path.stat()
    except OSError as exc:
        raise RobotFileError(f"{path}: cannot read: {exc}") from None
    key = (str(path.resolve()), stat.st_mtime_ns, stat.st_size)
    if key not in _CACHE:
        if len(_CACHE) > 256:
            _CACHE.clear()
        _CACHE[key] = _parse_file(path)
    return _CACHE[key]


def _parse_file(path: Path) -> Robot:
    shown = _shown(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise RobotFileError(f"{shown}: TOML syntax error: {exc}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise RobotFileError(f"{shown}: cannot read: {exc}") from None
    return robot_from_dict(data, shown)


def _shown(path: Path) -> str:
    try:
        return str(path.resolve().relative_to(Path.cwd()))
    except ValueError:
        return str(path)


def robot_from_dict(data: dict, file: str = "<robot>") -> Robot:
    """Build a validated Robot from parsed TOML ``data``; ``file`` names it in errors."""
    where = Where(file)
    check_keys(data, TOP_KEYS, where)
    name = need(data, "name", str, where)
    convention = need(data, "convention", str, where)
    if convention not in ("modified", "standard"):
        raise RobotFileError(f"{where.at('convention')}: must be \"modified\" or \"standard\", got {convention!r}")
    rows = need(data, "joints", list, where)
    if not rows:
        raise RobotFileError(f"{where.at('joints')}: at least one [[joints]] table is needed")
    joints = tuple(_joint(row, where.joint(i + 1)) for i, row in enumerate(rows))
    robot = Robot(
        name=name,
        title=need(data, "title", str, where),
        convention=convention,  # type: ignore[arg-type]
        joints=joints,
        gravity=vector(data.get("gravity", DEFAULT_GRAVITY), 3, where.at("gravity")),
        T_flange_tool=_tool(data.get("tool", {}), where),
        classification=_classification(data.get("classification", {}), where),
        source=_text(data, "source", where),
        description=_text(data, "description", where),
        path=file,
    )
    object.__setattr__(robot, "poses", _poses(data.get("poses", {}), joints, where))
    return robot


def _text(data: dict, key: str, where: Where) -> str:
    value = data.get(key, "")
    if not isinstance(value, str):
        raise RobotFileError(f"{where.at(key)}: must be a string")
    return value


def _joint(row: object, where: Where) -> Joint:
    if not isinstance(row, dict):
        raise RobotFileError(f"{where.at('')}: must be a table")
    check_keys(row, JOINT_KEYS, where)
    jtype = need(row, "type", str, where)
    if jtype not in ("R", "P"):
        raise RobotFileError(f"{where.at('type')}: must be \"R\" or \"P\", got {jtype!r}")
    scale = 1.0 if jtype == "P" else np.pi / 180.0
    limits = vector(need(row, "limits", list, where), 2, where.at("limits"))
    if not limits[0] < limits[1]:
        raise RobotFileError(f"{where.at('limits')}: lower must be below upper, got [{limits[0]:g}, {limits[1]:g}]")
    return Joint(
        type=jtype,  # type: ignore[arg-type]
        alpha=np.deg2rad(number(need(row, "alpha", (int, float), where), where.at("alpha"))),
        a=number(need(row, "a", (int, float), where), where.at("a")),
        d=number(need(row, "d", (int, float), where), where.at("d")),
        theta=np.deg2rad(number(need(row, "theta", (int, float), where), where.at("theta"))),
        limits=(float(limits[0] * scale), float(limits[1] * scale)),
        link=_link(need(row, "link", dict, where), where),
        motor=_motor(row["motor"], where) if "motor" in row else None,
        friction=_friction(row["friction"], where) if "friction" in row else None,
        name=_text(row, "name", where),
    )


def _link(table: dict, where: Where) -> Link:
    from app.geometry import shape_mass_properties

    check_keys(table, LINK_KEYS, where.sub("link"))
    shape = _shape(table.get("shape", []), where)
    given = [k for k in ("mass", "com", "inertia") if k in table]
    if shape:
        s_mass, s_com, s_inertia = shape_mass_properties(shape)
    elif "mass" in table and number(table["mass"], where.at("link.mass")) == 0.0:
        s_mass, s_com, s_inertia = 0.0, np.zeros(3), np.zeros((3, 3))
    else:
        missing = [k for k in ("mass", "com", "inertia") if k not in table]
        if missing:
            raise RobotFileError(f"{where.at('link.' + missing[0])}: missing (give mass, com and inertia, or a shape)")
        s_mass, s_com, s_inertia = 0.0, np.zeros(3), np.zeros((3, 3))
    mass = number(table["mass"], where.at("link.mass")) if "mass" in table else s_mass
    if mass < 0.0:
        raise RobotFileError(f"{where.at('link.mass')}: must be >= 0, got {mass:g}")
    scale = mass / s_mass if s_mass > 0.0 else 0.0
    com = vector(table["com"], 3, where.at("link.com")) if "com" in table else s_com
    lumped = table.get("lumped", False)
    if not isinstance(lumped, bool):
        raise RobotFileError(f"{where.at('link.lumped')}: must be true or false, got {lumped!r}")
    inertia = _inertia(table["inertia"], where, rigid_body=not lumped) if "inertia" in table else s_inertia * scale
    return Link(mass=float(mass), com=com, inertia=inertia, shape=shape, mass_from_shape=len(given) < 3)


def _inertia(table: object, where: Where, rigid_body: bool = True) -> np.ndarray:
    at = where.at("link.inertia")
    if not isinstance(table, dict):
        raise RobotFileError(f"{at}: must be a table {{ xx, yy, zz, xy, xz, yz }} [kg m^2] about the COM")
    check_keys(table, set(INERTIA_KEYS), where.sub("link.inertia"))
    missing = [k for k in INERTIA_KEYS if k not in table]
    if missing:
        raise RobotFileError(f"{at}.{missing[0]}: missing")
    xx, yy, zz, xy, xz, yz = (number(table[k], f"{at}.{k}") for k in INERTIA_KEYS)
    inertia = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
    check_inertia(inertia, at, rigid_body)
    return inertia


def check_inertia(inertia: np.ndarray, at: str, rigid_body: bool = True) -> None:
    """Raise RobotFileError unless ``inertia`` (3, 3) is PSD and, for a rigid body, meets the triangle inequality.

    ``rigid_body=False`` is for links the file marks ``lumped = true``: an
    identified or lumped model that no single rigid body has (the PUMA 560
    consensus data give link 1 only Iyy = 0.35 about its joint axis, and
    link 3 moments 0.066 + 0.0125 < 0.086); only PSD is required there.
    """
    principal = np.linalg.eigvalsh(inertia)
    tol = 1e-9 * max(float(np.trace(inertia)), 1e-12)
    if principal[0] < -tol:
        raise RobotFileError(f"{at}: not positive semi-definite (principal moments {np.round(principal, 9).tolist()})")
    if rigid_body and principal[0] + principal[1] < principal[2] - tol:
        raise RobotFileError(
            f"{at}: violates the triangle inequality I1 + I2 >= I3 (principal moments {np.round(principal, 9).tolist()})"
        )


def _shape(spec: object, where: Where) -> tuple[Primitive, ...]:
    items = [spec] if isinstance(spec, dict) else spec
    if not isinstance(items, list):
        raise RobotFileError(f"{where.at('link.shape')}: must be a table or an array of tables")
    return tuple(_primitive(item, where.sub(f"link.shape[{k}]")) for k, item in enumerate(items))


def _primitive(item: object, where: Where) -> Primitive:
    if not isinstance(item, dict):
        raise RobotFileError(f"{where.at('')}: must be a table")
    kind = need(item, "kind", str, where)
    if kind not in SHAPE_KEYS:
        raise RobotFileError(f"{where.at('kind')}: must be one of box, cylinder, sphere; got {kind!r}")
    check_keys(item, SHAPE_KEYS[kind], where)
    density = number(need(item, "density", (int, float), where), where.at("density"))
    if density < 0.0:
        raise RobotFileError(f"{where.at('density')}: must be >= 0, got {density:g}")
    color = item.get("color")
    fields: dict = {"kind": kind, "density": density, "color": None if color is None else _color(color, where)}
    if kind == "box":
        fields["size"] = _positive(vector(need(item, "size", list, where), 3, where.at("size")), where.at("size"))
    else:
        fields["radius"] = float(_positive(np.array([number(need(item, "radius", (int, float), where), where.at("radius"))]), where.at("radius"))[0])
    if kind == "cylinder":
        fields["p0"] = tuple(vector(need(item, "from", list, where), 3, where.at("from")))
        fields["p1"] = tuple(vector(need(item, "to", list, where), 3, where.at("to")))
        if np.allclose(fields["p0"], fields["p1"]):
            raise RobotFileError(f"{where.at('to')}: must differ from 'from'")
        fields["inner_radius"] = number(item.get("inner_radius", 0.0), where.at("inner_radius"))
        if not 0.0 <= fields["inner_radius"] < fields["radius"]:
            raise RobotFileError(f"{where.at('inner_radius')}: must be in [0, radius)")
    else:
        fields["center"] = tuple(vector(item.get("center", [0.0, 0.0, 0.0]), 3, where.at("center")))
    return Primitive(**fields)


def _positive(values: np.ndarray, at: str) -> tuple:
    if np.any(values <= 0.0):
        raise RobotFileError(f"{at}: must be > 0, got {values.tolist()}")
    return tuple(float(v) for v in values)


def _color(value: object, where: Where) -> tuple[int, int, int]:
    rgb = vector(value, 3, where.at("color"))
    if np.any(rgb < 0) or np.any(rgb > 255):
        raise RobotFileError(f"{where.at('color')}: components must be 0..255")
    return tuple(int(c) for c in rgb)  # type: ignore[return-value]


def _motor(table: object, where: Where) -> Motor:
    if not isinstance(table, dict):
        raise RobotFileError(f"{where.at('motor')}: must be a table")
    check_keys(table, {"inertia", "gear_ratio"}, where.sub("motor"))
    inertia = number(need(table, "inertia", (int, float), where.sub("motor")), where.at("motor.inertia"))
    if inertia < 0.0:
        raise RobotFileError(f"{where.at('motor.inertia')}: must be >= 0, got {inertia:g}")
    return Motor(inertia=inertia, gear_ratio=number(table.get("gear_ratio", 1.0), where.at("motor.gear_ratio")))


def _friction(table: object, where: Where) -> Friction:
    if not isinstance(table, dict):
        raise RobotFileError(f"{where.at('friction')}: must be a table")
    check_keys(table, {"viscous", "coulomb", "side"}, where.sub("friction"))
    side = table.get("side", "joint")
    if side not in ("motor", "joint"):
        raise RobotFileError(f"{where.at('friction.side')}: must be \"motor\" or \"joint\", got {side!r}")
    coulomb = vector(table.get("coulomb", [0.0, 0.0]), 2, where.at("friction.coulomb"))
    return Friction(
        viscous=number(table.get("viscous", 0.0), where.at("friction.viscous")),
        coulomb=(float(coulomb[0]), float(coulomb[1])),
        side=side,
    )


def _tool(table: object, where: Where) -> np.ndarray:
    from app.transforms import rot_x, rot_z, trans

    if not isinstance(table, dict):
        raise RobotFileError(f"{where.at('tool')}: must be a table {{ xyz = [...], rpy = [...] }}")
    check_keys(table, {"xyz", "rpy"}, where.sub("tool"))
    x, y, z = vector(table.get("xyz", [0.0, 0.0, 0.0]), 3, where.at("tool.xyz"))
    roll, pitch, yaw = np.deg2rad(vector(table.get("rpy", [0.0, 0.0, 0.0]), 3, where.at("tool.rpy")))
    cp, sp = np.cos(pitch), np.sin(pitch)
    rot_y = np.array([[cp, 0, sp, 0], [0, 1, 0, 0], [-sp, 0, cp, 0], [0, 0, 0, 1.0]])
    return trans(x, y, z) @ rot_z(yaw) @ rot_y @ rot_x(roll)


def _classification(table: object, where: Where) -> Classification:
    if not isinstance(table, dict):
        raise RobotFileError(f"{where.at('classification')}: must be a table")
    check_keys(table, {"code", "family", "status", "note"}, where.sub("classification"))
    status = table.get("status", "")
    if status not in ("", "sourced", "sourced family", "interpretation", "reference"):
        raise RobotFileError(
            f"{where.at('classification.status')}: must be sourced, sourced family, interpretation or reference; got {status!r}"
        )
    return Classification(**{k: str(v) for k, v in table.items()})


def _poses(table: object, joints: tuple[Joint, ...], where: Where) -> dict[str, np.ndarray]:
    if not isinstance(table, dict):
        raise RobotFileError(f"{where.at('poses')}: must be a table of name = [values]")
    poses = {}
    for name, values in table.items():
        poses[name] = joint_values(values, joints, where.at(f"poses.{name}"))
    return poses


def joint_values(values: object, joints: tuple[Joint, ...], at: str) -> np.ndarray:
    """(n,) SI joint values from user values in deg (R) / m (P), checked against the limits.

    Raises RobotFileError naming ``at``, the joint and the value on any problem.
    """
    q_user = vector(values, len(joints), at)
    q = np.array([v if j.is_prismatic else np.deg2rad(v) for v, j in zip(q_user, joints)])
    for i, (v, qi, j) in enumerate(zip(q_user, q, joints)):
        lo, hi = j.limits
        if not lo - 1e-9 <= qi <= hi + 1e-9:
            shown = (lo, hi) if j.is_prismatic else (np.rad2deg(lo), np.rad2deg(hi))
            raise RobotFileError(
                f"{at}: joint {i + 1} value {v:g} {j.unit} is outside its limits [{shown[0]:g}, {shown[1]:g}] {j.unit}"
            )
    return q
