"""A lit 3-D stick figure rendered offscreen with pyrender (spheres at the 17 markers,
cylinders along the stick segments).

pyrender draws through OpenGL; on a machine without a display it needs Mesa's EGL and
``PYOPENGL_PLATFORM=egl`` set before OpenGL is first imported (OSMesa fails under
pyrender's PyOpenGL 3.1.0 pin). :func:`require_egl` sets it and says which library is
missing when EGL cannot start. Software rendering gives tens of frames per second, so
bulk 2-D stimuli use :mod:`stimuli.raster`.
"""
from __future__ import annotations

import ctypes.util
import os

import numpy as np

from motion_core.errors import AffectlabError

from .display import EDGE_INDEX


class RendererUnavailable(AffectlabError, RuntimeError):
    """The 3-D renderer cannot start on this machine; the message says why."""


def require_egl():
    """Prepare PyOpenGL for headless EGL, or raise :class:`RendererUnavailable`."""
    current = os.environ.get("PYOPENGL_PLATFORM")
    if current not in (None, "egl"):
        raise RendererUnavailable(f"PYOPENGL_PLATFORM is {current!r}; the 3-D renderer needs 'egl' "
                                  f"(set it before OpenGL is imported)")
    missing = [lib for lib in ("EGL", "GL") if ctypes.util.find_library(lib) is None]
    if missing:
        raise RendererUnavailable(
            f"the 3-D renderer needs Mesa's EGL: library {', '.join('lib' + m for m in missing)} not found "
            f"(Debian: apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri)")
    os.environ["PYOPENGL_PLATFORM"] = "egl"
    try:
        import OpenGL  # noqa: F401
        import pyrender  # noqa: F401
    except ImportError as exc:
        raise RendererUnavailable(f"the 3-D renderer needs pyrender and PyOpenGL: {exc}") from None


def _segment_pose(a, b):
    """4x4 pose placing a unit-height cylinder (along z, centred) between points a and b."""
    d = b - a
    length = float(np.linalg.norm(d))
    pose = np.eye(4)
    pose[:3, 3] = (a + b) / 2
    if length < 1e-12:
        return pose, 0.0
    z = d / length
    helper = np.array([1.0, 0, 0]) if abs(z[0]) < 0.9 else np.array([0, 1.0, 0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    pose[:3, :3] = np.column_stack([x, np.cross(z, x), z])
    return pose, length


class StickFigureRenderer:
    """Offscreen 3-D renderer of the 17 markers: the scene is built once, then each
    frame only moves its nodes.

    Parameters
    ----------
    width, height : int
        Image size, pixels.
    joint_radius, bone_radius : float
        Sizes as fractions of the figure's height.
    colour : tuple of 3 float
        The figure's base colour, RGB in 0-1.
    background : tuple of 3 float
        RGB in 0-1.
    yfov_degrees : float
        The perspective camera's vertical field of view, degrees.

    Raises
    ------
    RendererUnavailable
        If ``PYOPENGL_PLATFORM`` is set to something other than ``egl``, Mesa's EGL or GL
        library, pyrender or PyOpenGL is missing, or EGL cannot create a context.
    """

    def __init__(self, width: int = 800, height: int = 600, *, joint_radius: float = 0.012,
                 bone_radius: float = 0.006, colour=(0.9, 0.9, 0.95), background=(0.0, 0.0, 0.0),
                 yfov_degrees: float = 30.0):
        require_egl()
        import pyrender
        import trimesh

        try:
            self.renderer = pyrender.OffscreenRenderer(int(width), int(height))
        except Exception as exc:  # pyrender raises bare exceptions from EGL/GL
            raise RendererUnavailable(f"EGL could not create an offscreen context ({exc}); "
                                      f"is Mesa's libEGL installed?") from None
        material = pyrender.MetallicRoughnessMaterial(baseColorFactor=(*colour, 1.0), metallicFactor=0.1,
                                                      roughnessFactor=0.7)
        sphere = pyrender.Mesh.from_trimesh(trimesh.creation.icosphere(2, radius=1.0), material=material)
        bone = pyrender.Mesh.from_trimesh(trimesh.creation.cylinder(radius=1.0, height=1.0, sections=12),
                                          material=material)
        self.scene = pyrender.Scene(bg_color=(*background, 1.0), ambient_light=(0.25, 0.25, 0.25))
        self.joints = [self.scene.add(sphere) for _ in range(17)]
        self.bones = [self.scene.add(bone) for _ in EDGE_INDEX]
        self.camera = self.scene.add(pyrender.PerspectiveCamera(yfov=np.radians(yfov_degrees),
                                                                aspectRatio=width / height))
        self.light = self.scene.add(pyrender.DirectionalLight(color=np.ones(3), intensity=3.0))
        self.yfov = np.radians(yfov_degrees)
        self.joint_radius, self.bone_radius = joint_radius, bone_radius

    def render_clip(self, positions: np.ndarray, camera=None, frame=None) -> np.ndarray:
        """Frames of a clip's markers (n_frames, 17, 3), seen by a
        :class:`~stimuli.projection.Camera` in the body's frame (as the 2-D display);
        returns (n_frames, height, width, 3) uint8.

        Parameters
        ----------
        positions : ndarray, shape (n_frames, 17, 3)
            Marker positions (:func:`motion_core.families.marker_positions`), skeleton units,
            in the order of :data:`~motion_core.families.MARKERS`.
        camera : Camera, optional
            Azimuth and elevation of the view; ``Camera()`` by default.
        frame : tuple of 3 ndarray, optional
            (left, up, facing) from :func:`~stimuli.projection.body_frame`; by default from
            the hips with y up.

        Returns
        -------
        ndarray of uint8, shape (n_frames, height, width, 3)
            The camera stands far enough for the whole clip to fit the field of view.

        Raises
        ------
        ParameterError
            If the body frame cannot be found from the hips.
        """
        from motion_core.families import MARKERS

        from .projection import Camera, body_frame, view_coordinates

        camera = camera or Camera()
        frame = frame or body_frame(positions, MARKERS.index("left_hip"), MARKERS.index("right_hip"))
        view = view_coordinates(positions, camera, frame)
        size = float(np.ptp(view[..., 1])) or 1.0
        # far enough that the whole clip fits the vertical field of view, with a margin
        dist = 0.6 * size / np.tan(self.yfov / 2) + float(view[..., 2].max())
        pose = np.eye(4)
        pose[2, 3] = dist
        self.scene.set_pose(self.camera, pose)
        self.scene.set_pose(self.light, pose)
        return np.stack([self._frame(v, size) for v in view])

    def _frame(self, pts, size):
        r_joint, r_bone = self.joint_radius * size, self.bone_radius * size
        for node, p in zip(self.joints, pts):
            m = np.diag([r_joint, r_joint, r_joint, 1.0])
            m[:3, 3] = p
            self.scene.set_pose(node, m)
        for node, (a, b) in zip(self.bones, EDGE_INDEX):
            pose, length = _segment_pose(pts[a], pts[b])
            self.scene.set_pose(node, pose @ np.diag([r_bone, r_bone, max(length, 1e-9), 1.0]))
        colour, _ = self.renderer.render(self.scene)
        return np.asarray(colour[..., :3], dtype=np.uint8)

    def close(self):
        self.renderer.delete()
