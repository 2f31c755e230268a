"""Colour names for real camera images, robust to the camera's white balance and
exposure.

1. **White balance** (:func:`white_balance`) — a camera's white balance leaves a tint
   (a RealSense under cool light makes white things blue; a Kinect, magenta).  It is
   measured on the frame's bright near-neutral pixels (CIELAB lightness of at least
   ``BRIGHT_L``, chroma at most ``NEAR_NEUTRAL``: white and grey surfaces, whatever
   their share of the image — unlike the grey-world average, which a wooden table
   fills with its own colour): the median linear RGB of their brightest 30 % is made
   grey by one gain per channel (von Kries), raised to ``ADAPTATION`` (half the tint is
   taken out: near-neutral surfaces are not all white, and a colour cast wrongly taken
   out does as much harm as one left in), each within ``1 / MAX_GAIN .. MAX_GAIN``.
2. **Pixel names** (:func:`pixel_names`) — in CIELAB (lightness L, chroma C, hue angle
   h), a pixel of chroma under ``ACHROMATIC_CHROMA`` is white, grey or black by its
   lightness; otherwise its hue sector names it (the sectors' edges lie midway between
   the CIELAB hues of the colour terms' focal colours: red ~40°, orange ~56°, yellow
   ~103°, green ~137°, blue ~300°-306°, purple ~320°), with dark, dull orange and yellow
   called brown and light red (and light purple) called pink.
3. **Object colour** (:func:`colour_distribution`) — the share of an object's pixels
   each name gets, each pixel weighted by its chroma: a red can with a white label and
   a silver lid is red.

The names are the eleven basic colour terms (Berlin & Kay): :data:`COLOUR_NAMES`.
"""

from __future__ import annotations

import cv2
import numpy as np

from tgg_cli.recording.types import COLOUR_NAMES

ACHROMATIC_CHROMA = 11.0  # CIELAB chroma under which a pixel has no hue
MIN_WEIGHT = 0.15  # the vote of a pixel of no chroma against a vivid one's
FLOOR = 1e-3  # every name keeps this much (the detector knows all of them)
WHITE_L, BLACK_L = 72.0, 28.0  # lightness of white (above) and black (below)
BRIGHT_L, NEAR_NEUTRAL, MAX_GAIN = 60.0, 20.0, 1.25  # white balance: reference pixels, cap
ADAPTATION = 0.5  # share of the measured tint taken out (partial adaptation)


def lab_of(rgb: np.ndarray, gains: np.ndarray | None = None) -> np.ndarray:
    """CIELAB (L 0..100, a, b) of RGB uint8 pixels (..., 3), float32; with ``gains``
    (3,), the linear channels are scaled by them first (:func:`white_balance`)."""
    shape = rgb.shape
    f = rgb.reshape(-1, 1, 3).astype(np.float32) / 255.0
    if gains is not None:
        lin = np.where(f <= 0.04045, f / 12.92, ((f + 0.055) / 1.055) ** 2.4) * gains
        lin = np.clip(lin, 0.0, 1.0)
        f = np.where(lin <= 0.0031308, lin * 12.92, 1.055 * lin ** (1 / 2.4) - 0.055)
        f = f.astype(np.float32)
    return cv2.cvtColor(f, cv2.COLOR_RGB2Lab).reshape(shape)


def white_balance(rgb: np.ndarray) -> np.ndarray:
    """Von Kries gains (3,) of the linear channels that make a frame's bright
    near-neutral pixels grey (module doc, step 1); ones when it has too few.

    rgb : array, shape (..., 3), uint8 — the frame (any sample of its pixels).
    """
    px = rgb.reshape(-1, 3)
    lab = lab_of(px)
    L, C = lab[:, 0], np.hypot(lab[:, 1], lab[:, 2])
    cand = (L >= BRIGHT_L) & (C <= NEAR_NEUTRAL)
    if cand.sum() < max(20, 0.005 * len(px)):
        return np.ones(3, np.float32)
    top = cand & (L >= np.percentile(L[cand], 70))
    f = px[top].astype(np.float32) / 255.0
    lin = np.where(f <= 0.04045, f / 12.92, ((f + 0.055) / 1.055) ** 2.4)
    ref = np.median(lin, axis=0)
    gains = (ref.mean() / np.maximum(ref, 1e-6)) ** ADAPTATION
    return np.clip(gains, 1.0 / MAX_GAIN, MAX_GAIN).astype(np.float32)


# hue sectors (CIELAB hue angle, degrees): (start, name), each up to the next start
_SECTORS = (
    (15.0, "red"),
    (48.0, "orange"),
    (75.0, "yellow"),
    (118.0, "green"),
    (205.0, "blue"),
    (313.0, "purple"),
    (335.0, "red"),
)


def pixel_names(lab: np.ndarray) -> np.ndarray:
    """Colour name index (into :data:`COLOUR_NAMES`) of CIELAB pixels (n, 3) -> (n,)."""
    L, a, b = lab[:, 0], lab[:, 1], lab[:, 2]
    C = np.hypot(a, b)
    h = np.degrees(np.arctan2(b, a)) % 360.0
    idx = {n: COLOUR_NAMES.index(n) for n in COLOUR_NAMES}
    out = np.full(len(lab), idx["red"], np.int64)  # hue 335..15: red or pink
    for start, name in _SECTORS:
        out[h >= start] = idx[name]
    out[h < _SECTORS[0][0]] = idx["red"]
    # red and the wrap sector: light is pink
    reddish = (out == idx["red"]) | (out == idx["pink"])
    out[reddish] = idx["red"]
    out[reddish & (L >= 65.0) & (C < 50.0)] = idx["pink"]
    out[(h >= 313.0) & (h < 335.0) & (L >= 65.0)] = idx["pink"]
    warm = (out == idx["orange"]) | (out == idx["yellow"])
    out[warm & (L < 45.0) & (C < 60.0)] = idx["brown"]
    grey = C < ACHROMATIC_CHROMA + np.clip((35.0 - L) * 0.2, 0.0, 6.0)  # dark: less hue
    out[grey] = idx["grey"]
    out[grey & (L >= WHITE_L)] = idx["white"]
    out[grey & (L < BLACK_L)] = idx["black"]
    return out


def colour_distribution(lab: np.ndarray) -> dict[str, float]:
    """P(colour name) of one object from its CIELAB pixels (n, 3) (module doc, step 3).

    Each pixel votes for its name with the weight of its chroma (``(C - 5) / 25``,
    within ``MIN_WEIGHT .. 1``): people name an object by its vivid colour, not by its
    highlights, shadows or a metal lid, while an object of no vivid colour is named by
    the lightness of most of it.
    """
    if len(lab) == 0:
        return {n: 1.0 / len(COLOUR_NAMES) for n in COLOUR_NAMES}
    names = pixel_names(lab)
    C = np.hypot(lab[:, 1], lab[:, 2])
    w = np.clip((C - 5.0) / 25.0, MIN_WEIGHT, 1.0)
    votes = np.bincount(names, weights=w, minlength=len(COLOUR_NAMES)) / w.sum()
    votes = (votes + FLOOR) / (1.0 + FLOOR * len(COLOUR_NAMES))
    return {n: float(v) for n, v in zip(COLOUR_NAMES, votes, strict=True)}
