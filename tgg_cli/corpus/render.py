"""Offscreen RGB-D (and segmentation) rendering of the tabletop, plus a sensor model.

One ``mjr_render`` gives both the colour and the depth buffer (read together
with ``mjr_readPixels``); the z-buffer is converted to metric depth along the
optical axis (OpenCV's depth: the camera-frame Z).  Segmentation is a second
pass with MuJoCo's ID colours, done only when asked for.  Shadows are off.

Images come out in tgg's conventions: row 0 at the top, colour RGB uint8,
depth in millimetres as uint16 with 0 = no reading.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco  # noqa: E402

from tgg_cli.corpus.world import ARM_GROUP  # noqa: E402


class RGBDCamera:
    """Renders the model's ``head`` camera.

    Parameters
    ----------
    model : mujoco.MjModel
    width, height : int
        Image size [px]; must match the intrinsics the recording carries.
    """

    def __init__(self, model: mujoco.MjModel, width: int, height: int, camera: str = "head"):
        self.model = model
        self.width, self.height = int(width), int(height)
        self._gl = mujoco.GLContext(max(self.width, 640), max(self.height, 480))
        self._gl.make_current()
        self._scene = mujoco.MjvScene(model, maxgeom=2000)
        self._con = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_150)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._con)
        self._con.readDepthMap = mujoco.mjtDepthMap.mjDEPTH_ZEROFAR
        self._rect = mujoco.MjrRect(0, 0, self.width, self.height)
        self._cam = mujoco.MjvCamera()
        self._cam.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self._cam.fixedcamid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, camera)
        self._opt = mujoco.MjvOption()
        self._opt_noarm = mujoco.MjvOption()
        self._opt_noarm.geomgroup[ARM_GROUP] = 0
        self._pert = mujoco.MjvPerturb()
        self._rgb = np.empty((self.height, self.width, 3), np.uint8)
        self._z = np.empty((self.height, self.width), np.float32)
        extent = model.stat.extent
        near = np.float32(model.vis.map.znear * extent)
        far = np.float32(model.vis.map.zfar * extent)
        c = -(far + near) / (far - near)
        d = -(np.float32(2) * far * near) / (far - near)
        self._c = np.float32(-0.5) * c - np.float32(0.5)  # reversed-Z, as mujoco.Renderer
        self._d = np.float32(-0.5) * d
        self._far = float(far)

    def render(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """Colour (H, W, 3) uint8 RGB and depth (H, W) float32 metres (0 = background)."""
        self._gl.make_current()
        mujoco.mjv_updateScene(
            self.model,
            data,
            self._opt,
            self._pert,
            self._cam,
            mujoco.mjtCatBit.mjCAT_ALL,
            self._scene,
        )
        mujoco.mjr_render(self._rect, self._scene, self._con)
        mujoco.mjr_readPixels(self._rgb, self._z, self._rect, self._con)
        depth = self._d / (self._z + self._c)
        depth[depth > 0.98 * self._far] = 0.0
        return self._rgb[::-1].copy(), depth[::-1].copy()

    def segment(self, data: mujoco.MjData, *, arm: bool = True) -> np.ndarray:
        """Geom id per pixel (H, W) int32, -1 for background; ``arm=False`` hides the arm."""
        self._gl.make_current()
        mujoco.mjv_updateScene(
            self.model,
            data,
            self._opt if arm else self._opt_noarm,
            self._pert,
            self._cam,
            mujoco.mjtCatBit.mjCAT_ALL,
            self._scene,
        )
        flags = self._scene.flags
        flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = True
        flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = True
        try:
            mujoco.mjr_render(self._rect, self._scene, self._con)
            mujoco.mjr_readPixels(self._rgb, None, self._rect, self._con)
        finally:
            flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = False
            flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = False
        img = self._rgb[::-1].astype(np.int32)
        segid = img[..., 0] + (img[..., 1] << 8) + (img[..., 2] << 16)
        n = self._scene.ngeom
        lut = np.full(n + 2, -1, np.int32)
        for g in self._scene.geoms[:n]:
            if g.segid >= 0 and g.objtype == mujoco.mjtObj.mjOBJ_GEOM:
                lut[g.segid + 1] = g.objid
        return lut[np.clip(segid, 0, n + 1)]

    def close(self) -> None:
        if self._con is not None:
            self._con.free()
            self._con = None
        if self._gl is not None:
            self._gl.free()
            self._gl = None

    def __enter__(self) -> RGBDCamera:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


@dataclass
class SensorNoise:
    """A structured-light RGB-D sensor's imperfections (hyper-parameters).

    Depth follows a Kinect-like disparity model: depth z maps to disparity
    ``f_ir * baseline / z``, quantised in sub-pixel steps of
    ``1 / disparity_subpixels`` pixels, so depth comes in plateaus (about 3 mm
    apart at 1 m, 12 mm at 2 m).  The disparity error has a smooth part and a
    per-pixel fixed pattern (both frozen for one recording, as a sensor's
    calibration residual is) plus temporal flicker: each frame a random
    ``flicker`` fraction of pixels reads one step off.  Readings drop out next to
    depth discontinuities (the projector's shadow; a fixed part and a flickering
    part), in a few random blobs, and beyond ``max_range``.  Colour gets a
    per-frame gain (light flicker) and per-pixel Gaussian noise.  Keeping the
    noise mostly frozen in time is what lets depth compress to a few kB a frame.
    """

    f_ir: float = 580.0  # the IR camera's focal length [px]
    baseline: float = 0.075  # projector-camera baseline [m]
    disparity_subpixels: float = 8.0  # disparity quantisation steps per pixel
    field_sigma: float = 0.06  # smooth disparity error [px], frozen per recording
    pattern_sigma: float = 0.03  # per-pixel disparity error [px], frozen per recording
    flicker: float = 0.005  # fraction of pixels one step off in each frame
    edge_dropout: float = 0.5  # P(no reading) next to a depth discontinuity
    edge_jump: float = 0.03  # depth jump that counts as a discontinuity [m]
    blob_dropouts: float = 1.0  # mean number of dropout blobs per frame
    max_range: float = 3.5  # [m]
    colour_sigma: float = 1.5  # per-pixel colour noise [intensity levels]
    gain_sigma: float = 0.012  # per-frame brightness flicker (relative)

    def sensor(self, height: int, width: int, rng: np.random.Generator) -> Sensor:
        """A sensor with this noise and its frozen error pattern drawn from ``rng``."""
        return Sensor(self, height, width, rng)


class Sensor:
    """One sensor instance: :class:`SensorNoise` plus the recording's frozen error pattern."""

    def __init__(self, noise: SensorNoise, height: int, width: int, rng: np.random.Generator):
        import cv2

        self.noise, self.rng = noise, rng
        h, w = height, width
        coarse = rng.normal(0.0, noise.field_sigma, (h // 40 + 2, w // 40 + 2))
        self.pattern_ = cv2.resize(coarse, (w, h), interpolation=cv2.INTER_LINEAR) + rng.normal(
            0.0, noise.pattern_sigma, (h, w)
        )
        self.edge_drop_ = rng.random((h, w)) < noise.edge_dropout
        # a bank of colour-noise images (offset by +32 so they fit uint8), one drawn per frame
        bank = rng.normal(32.0, noise.colour_sigma, (4, h, w, 3))
        self._colour_bank = np.clip(np.round(bank), 0, 255).astype(np.uint8)

    def depth_mm(self, depth_m: np.ndarray) -> np.ndarray:
        """Noisy depth (H, W) uint16 millimetres, 0 = no reading, from clean metres (H, W)."""
        import cv2

        nz, rng = self.noise, self.rng
        h, w = depth_m.shape
        valid = (depth_m > 0.2) & (depth_m < nz.max_range)
        fb = nz.f_ir * nz.baseline
        q = nz.disparity_subpixels
        disp = np.where(valid, fb / np.maximum(depth_m, 1e-3), 0.0) + self.pattern_
        steps = np.round(disp * q).ravel()
        flick = rng.integers(0, h * w, size=rng.binomial(h * w, nz.flicker))
        steps[flick] += rng.choice((-1.0, 1.0), size=len(flick))
        steps = steps.reshape(h, w)
        disp = steps / q
        out = np.where(valid & (disp > 0), fb / np.maximum(disp, 1e-6), 0.0)
        gx = np.abs(np.diff(depth_m, axis=1, prepend=depth_m[:, :1]))
        gy = np.abs(np.diff(depth_m, axis=0, prepend=depth_m[:1, :]))
        edge = ((gx > nz.edge_jump) | (gy > nz.edge_jump)).astype(np.uint8)
        edge = cv2.dilate(edge, np.ones((2, 2), np.uint8)).astype(bool)
        drop = edge & self.edge_drop_
        e = np.flatnonzero(edge)
        if len(e):  # a tenth of the edge pixels flicker between reading and dropping out
            f = e[rng.random(len(e)) < 0.1]
            drop.ravel()[f] = ~drop.ravel()[f]
        for _ in range(rng.poisson(nz.blob_dropouts)):
            cx, cy = int(rng.integers(0, w)), int(rng.integers(0, h))
            r = int(rng.integers(2, 7))
            drop[max(0, cy - r) : cy + r, max(0, cx - r) : cx + r] = True
        out[drop] = 0.0
        return np.clip(np.round(out * 1000.0), 0, 65535).astype(np.uint16)

    def colour(self, rgb: np.ndarray) -> np.ndarray:
        """Noisy colour (H, W, 3) uint8 from a clean render (H, W, 3) uint8."""
        nz, rng = self.noise, self.rng
        import cv2

        gain = 1.0 + rng.normal(0.0, nz.gain_sigma)
        bank = self._colour_bank[int(rng.integers(len(self._colour_bank)))]
        return cv2.addWeighted(rgb, gain, bank, 1.0, -32.0)
