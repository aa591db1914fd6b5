"""An OpenGL robot camera (``mujoco.Renderer``) with the ray-cast camera's intrinsics and pose.

It sits where :mod:`avs_jax.sensing.camera` puts its pinhole: ``Static.camera_height_m``
above the robot's (x, y), looking along the heading φ, level, with the same image size and
square pixels. The ray-cast camera's horizontal field of view ``Static.fov_rad`` gives the
focal length f = (W / 2) / tan(fov / 2) in pixels, and so the vertical field of view
2 atan((H / 2) / f) that MuJoCo's free camera takes. The robot's geoms are moved to a geom
group the renderer hides, as the ray camera excludes the robot's body.

OpenGL gives depth along the optical axis; :func:`gl_render` converts it to distance along
each pixel's ray (the ray camera's ``range_m``): d_ray = d_axis · sqrt(1 + u² + v²) with
(u, v) the pixel centre's offsets from the image centre over f. Pixels farther than
``Static.max_range_m`` (and background) are ``inf``, as for the ray camera. Images are in the
ray camera's convention: row 0 at the top, column 0 at the left.

Headless rendering uses EGL: ``MUJOCO_GL`` is set to ``egl`` if unset when this module is
imported; if MuJoCo was already imported with ``MUJOCO_GL`` unset, EGL is chosen for the
renderers made here. :class:`GLUnavailableError` is raised when no GL context can be made.
"""

from __future__ import annotations

import os
import platform

os.environ.setdefault("MUJOCO_GL", "egl")

import copy  # noqa: E402

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

from avs_jax.config import Static  # noqa: E402
from avs_jax.world.scene import ROBOT_BODY, ROBOT_PREFIX  # noqa: E402

ROBOT_BODY_NAME = ROBOT_PREFIX + ROBOT_BODY
"""The robot's body in a template's model."""
HIDDEN_GROUP = mujoco.mjNGROUP - 1
"""Geom group the robot's geoms are moved to; the renderer hides it."""
NEAR_M = 0.05
"""Near clipping plane (m); obstacles keep the camera at least the robot radius away."""
FAR_MARGIN = 1.5
"""The far clipping plane is this times ``Static.max_range_m``."""


class GLUnavailableError(RuntimeError):
    """No OpenGL context could be created (no EGL device or driver)."""


def focal_px(static: Static) -> float:
    """The ray camera's focal length in pixels: (W / 2) / tan(fov / 2)."""
    return (static.image_width / 2) / np.tan(static.fov_rad / 2)


def vertical_fov_deg(static: Static) -> float:
    """Vertical field of view (degrees) of the ray camera's square-pixel pinhole."""
    return float(np.degrees(2 * np.arctan((static.image_height / 2) / focal_px(static))))


def ray_over_axis(static: Static) -> np.ndarray:
    """(H, W) float32: distance along each pixel's ray per unit of depth along the axis."""
    f = focal_px(static)
    w, h = static.image_width, static.image_height
    u = (np.arange(w) + 0.5 - w / 2) / f
    v = (np.arange(h) + 0.5 - h / 2) / f
    uu, vv = np.meshgrid(u, v)
    return np.sqrt(1 + uu**2 + vv**2).astype(np.float32)


def robot_geoms(model: mujoco.MjModel) -> np.ndarray:
    """(R,) int geom ids of the robot's body and the bodies below it (empty if none)."""
    try:
        robot = model.body(ROBOT_BODY_NAME).id
    except KeyError:
        return np.zeros(0, int)
    return np.nonzero(model.body_rootid[model.geom_bodyid] == robot)[0]


def gl_model(model: mujoco.MjModel, static: Static) -> mujoco.MjModel:
    """A copy of ``model`` set up for the camera: free-camera vertical FOV, clipping planes,
    an offscreen buffer at least the image size, the robot's geoms in :data:`HIDDEN_GROUP`."""
    m = copy.copy(model)
    m.vis.global_.fovy = vertical_fov_deg(static)
    m.vis.global_.offwidth = max(int(m.vis.global_.offwidth), static.image_width)
    m.vis.global_.offheight = max(int(m.vis.global_.offheight), static.image_height)
    extent = float(m.stat.extent)
    m.vis.map.znear = NEAR_M / extent
    m.vis.map.zfar = FAR_MARGIN * static.max_range_m / extent
    m.geom_group[robot_geoms(m)] = HIDDEN_GROUP
    return m


def free_camera(pose: np.ndarray, static: Static) -> mujoco.MjvCamera:
    """A level free camera at ``camera_height_m`` above (3,) pose (x, y, φ), looking along φ."""
    x, y, phi = (float(v) for v in np.asarray(pose)[:3])
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.distance = 1.0
    cam.azimuth = float(np.degrees(phi))
    cam.elevation = 0.0
    cam.lookat[:] = (x + np.cos(phi), y + np.sin(phi), static.camera_height_m)
    return cam


def _choose_egl() -> None:
    """Use EGL for new renderers if MuJoCo was imported with ``MUJOCO_GL`` unset (Linux)."""
    from mujoco.rendering.classic import gl_context

    if getattr(gl_context, "_MUJOCO_GL", None) == "" and platform.system() == "Linux":
        try:
            from mujoco.egl import GLContext
        except ImportError as e:
            raise GLUnavailableError(f"OpenGL camera: cannot load EGL ({e})") from e
        gl_context.GLContext = GLContext


class GLCamera:
    """A ``mujoco.Renderer`` for one world model; :meth:`render` shoots from a pose.

    Use as a context manager (or call :meth:`close`) to free the GL context.
    """

    def __init__(self, model: mujoco.MjModel, static: Static):
        self.static = static
        self.model = gl_model(model, static)
        self.data = mujoco.MjData(self.model)
        mujoco.mj_forward(self.model, self.data)
        self.option = mujoco.MjvOption()
        self.option.geomgroup[:] = 1
        self.option.geomgroup[HIDDEN_GROUP] = 0
        self.scale = ray_over_axis(static)
        _choose_egl()
        try:
            self.renderer = mujoco.Renderer(self.model, static.image_height, static.image_width)
        except Exception as e:  # the GL backends raise several types
            backend = os.environ.get("MUJOCO_GL", "")
            raise GLUnavailableError(
                f"OpenGL camera: cannot create a GL context (MUJOCO_GL={backend!r}): {e}"
            ) from e

    def render(self, pose: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(H, W, 3) uint8 RGB and (H, W) float32 distance along each ray (m, inf beyond
        ``max_range_m``) from (3,) pose (x, y, φ); row 0 at the top, column 0 at the left."""
        r = self.renderer
        r.update_scene(self.data, free_camera(pose, self.static), self.option)
        r.disable_depth_rendering()
        rgb = r.render().copy()
        r.enable_depth_rendering()
        axis = r.render().astype(np.float32)
        r.disable_depth_rendering()
        ray = axis * self.scale
        return rgb, np.where(ray <= self.static.max_range_m, ray, np.inf).astype(np.float32)

    def close(self) -> None:
        self.renderer.close()

    def __enter__(self) -> GLCamera:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def gl_render(
    model: mujoco.MjModel, pose: np.ndarray, static: Static
) -> tuple[np.ndarray, np.ndarray]:
    """One OpenGL view of a world ``model`` (e.g. from ``batch.world_mj_model``) from (3,)
    pose: ((H, W, 3) uint8 RGB, (H, W) float32 metres along each ray, inf on a miss)."""
    with GLCamera(model, static) as cam:
        return cam.render(pose)
