"""The 3D scene of one session: a solid robot, its goal-pose ghost, frames and COM markers.

Meshes are sent once per robot; after that, animation only moves one scene
node per link (``T_world_link`` from the forward kinematics), grouped in one
``atomic()`` block so a pose arrives whole.  Node names: ``/robot/L{i}``
(link i; L0 is the fixed base), meshes are their children.
"""

from __future__ import annotations

from collections.abc import Callable
from contextlib import AbstractContextManager
from typing import Any

import numpy as np
import trimesh

from app.kinematics import link_frames
from app.robot import Robot
from app.transforms import quat_wxyz
from app.ui.meshes import com_markers, robot_visuals

GHOST_OPACITY = 0.22


def display_transform(robot: Robot) -> np.ndarray:
    """(4, 4) placement of the robot's base frame in the displayed world: its gravity points down (-z).

    Robots that hang from their base (e.g. a pendulum with gravity along +x)
    are lifted so they swing above the floor.
    """
    g = np.asarray(robot.gravity, dtype=float)
    T = np.eye(4)
    if np.linalg.norm(g) > 0 and not np.allclose(g / np.linalg.norm(g), (0.0, 0.0, -1.0)):
        T = trimesh.geometry.align_vectors(g, [0.0, 0.0, -1.0])
        reach = float(np.sum([abs(j.a) + abs(j.d) for j in robot.joints])) + np.linalg.norm(robot.T_flange_tool[:3, 3])
        T[2, 3] = 1.15 * reach
    return T


def visual_bounds(robot: Robot, visuals: list, T_display: np.ndarray) -> tuple[np.ndarray, float]:
    """Centre (3,) and radius [m] of the robot's solids at its home and goal poses, in the displayed world."""
    rest = np.clip(np.zeros(robot.n), robot.lower, robot.upper)
    poses = [robot.poses.get("home", rest), robot.poses.get("goal", rest)]
    corners = []
    for q in poses:
        T = T_display[None] @ link_frames(robot, q)
        for v in visuals:
            lo, hi = v.mesh.bounds
            box = np.array([[x, y, z, 1.0] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
            corners.append(box @ T[v.link].T)
    points = np.concatenate(corners)[:, :3]
    lo, hi = points.min(axis=0), points.max(axis=0)
    return (lo + hi) / 2.0, max(float(np.linalg.norm(hi - lo)) / 2.0, 0.2)


class RobotScene:
    """Scene nodes of one robot in one client (or the shared server scene)."""

    def __init__(self, scene: Any, atomic: Callable[[], AbstractContextManager], robot: Robot, per_link_colors: bool = True) -> None:
        self.scene, self.atomic, self.robot = scene, atomic, robot
        self.visuals = robot_visuals(robot, per_link_colors=per_link_colors)
        T = display_transform(robot)
        self.center, self.size = visual_bounds(robot, self.visuals, T)
        self.roots = [scene.add_frame(name, show_axes=False, wxyz=tuple(quat_wxyz(T[:3, :3])), position=tuple(T[:3, 3]))
                      for name in ("/robot", "/ghost")]
        self.nodes = self._add_robot("/robot", opacity=None)
        self.ghost = self._add_robot("/ghost", opacity=GHOST_OPACITY)
        self.axes = [scene.add_frame(f"/robot/L{i}/axes", axes_length=0.15 * self.size, axes_radius=0.006 * self.size, visible=False)
                     for i in range(robot.n + 1)]
        self.coms = [scene.add_icosphere(f"/robot/L{i}/com", radius=0.03 * self.size, color=(250, 200, 0), position=tuple(p), visible=False)
                     for i, p in com_markers(robot)]
        for node in self.ghost:
            node.visible = False

    def _add_robot(self, root: str, opacity: float | None) -> list[Any]:
        nodes = [self.scene.add_frame(f"{root}/L{i}", show_axes=False) for i in range(self.robot.n + 1)]
        for visual in self.visuals:
            mesh: trimesh.Trimesh = visual.mesh
            self.scene.add_mesh_simple(
                f"{root}/L{visual.link}/{visual.name.replace('/', '_')}",
                vertices=np.asarray(mesh.vertices, dtype=np.float32),
                faces=np.asarray(mesh.faces, dtype=np.uint32),
                color=visual.color,
                opacity=opacity,
                cast_shadow=False,
                receive_shadow=False,
            )
        return nodes

    def _place(self, nodes: list[Any], q: np.ndarray) -> None:
        T = link_frames(self.robot, q)
        wxyz = quat_wxyz(T[:, :3, :3])
        with self.atomic():
            for node, pos, quat in zip(nodes, T[:, :3, 3], wxyz):
                node.position = tuple(float(v) for v in pos)
                node.wxyz = tuple(float(v) for v in quat)

    def set_pose(self, q: np.ndarray) -> None:
        """Move the robot to joint values q (n,) [rad | m]."""
        self._place(self.nodes, q)

    def set_ghost(self, q: np.ndarray) -> None:
        """Pose the translucent ghost (the goal configuration)."""
        self._place(self.ghost, q)

    def show(self, frames: bool | None = None, coms: bool | None = None, ghost: bool | None = None) -> None:
        """Toggle link frames, centre-of-mass markers and the goal ghost."""
        with self.atomic():
            for flag, handles in ((frames, self.axes), (coms, self.coms), (ghost, self.ghost)):
                if flag is not None:
                    for handle in handles:
                        handle.visible = flag

    def remove(self) -> None:
        """Remove every node of this robot (switching robots); children go with their roots."""
        for root in self.roots:
            root.remove()


def camera_view(center: np.ndarray, radius: float) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """(position, look_at) [m] of a three-quarter view that frames a sphere of ``radius`` about ``center``."""
    direction = np.array([1.9, -2.3, 1.1]) / np.linalg.norm([1.9, -2.3, 1.1])
    position = np.asarray(center) + 2.6 * radius * direction
    return tuple(float(v) for v in position), tuple(float(v) for v in center)


def frame_camera(camera: Any, center: np.ndarray, radius: float) -> None:
    """Point a viser camera (a client's, or the server's initial camera) at the robot."""
    position, look_at = camera_view(center, radius)
    camera.position, camera.look_at = position, look_at


def add_environment(scene: Any, size: float) -> None:
    """Ground grid (z = 0 in the base frame, z up) and lights, once per client."""
    scene.set_up_direction("+z")
    extent = max(4.0, 4.0 * size)
    scene.add_grid("/ground", width=extent, height=extent, plane="xy", cell_size=0.1, section_size=0.5,
                   cell_color=(215, 215, 215), section_color=(160, 160, 160), shadow_opacity=0.2)
    # Plain lights, no shadows, no image-based lighting: in software WebGL (classroom laptops, headless
    # tests) the environment map and shadows doubled the cost of every frame.
    scene.configure_environment_map(hdri=None)
    scene.configure_default_lights(enabled=True, cast_shadow=False)
    scene.add_light_hemisphere("/lights/sky", sky_color=(255, 255, 255), ground_color=(120, 120, 130), intensity=1.2)
