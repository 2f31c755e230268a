"""The corpus objects: shapes, sizes, colours and masses (paper §4.2, YCB-like).

Eight objects as in the paper (3 fruit, 3 cups, 2 boxes; red, green or yellow;
small or large) plus a can, which the paper's worked examples need.  Each entry
describes a free rigid body made of MuJoCo primitive geoms:

* fruit: a sphere or an ellipsoid;
* cup: an open cylinder, i.e. a thin disc for the bottom and ``CUP_WALLS`` thin
  boxes around the rim;
* box: a box lying flat (so another object can stand on it);
* can: a closed cylinder.

Sizes are full extents along the object's own x, y, z in metres; the world
extent of an object is the same because corpus objects only rotate about z by
multiples of 90 degrees or not at all.
"""

from __future__ import annotations

from dataclasses import dataclass

COLOUR_RGB = {
    "red": (0.80, 0.08, 0.07),
    "green": (0.10, 0.58, 0.15),
    "yellow": (0.95, 0.80, 0.08),
}
SKIN_RGB = (0.86, 0.64, 0.52)  # the person's hand
SLEEVE_RGB = (0.18, 0.26, 0.55)  # the person's sleeve (blue shirt)
TABLE_RGB = (0.58, 0.56, 0.53)  # neutral light grey-beige laminate
FLOOR_RGB = (0.25, 0.25, 0.27)
BIN_RGB = (0.30, 0.33, 0.38)

CUP_WALLS = 10  # rim segments of an open cylinder
CUP_WALL_THICKNESS = 0.006


@dataclass(frozen=True)
class ObjectKind:
    """One catalogue entry: what an object is and how to build it."""

    name: str  # catalogue key, e.g. "red-apple"
    cls: str  # fruit | cup | box | can
    colour: str  # red | green | yellow
    size: str  # small | large
    shape: str  # sphere | ellipsoid | open-cylinder | box | cylinder
    extent: tuple[float, float, float]  # full size along x, y, z [m]
    mass: float  # [kg]
    noun: str  # everyday name used in example sentences ("cracker box")

    @property
    def half_height(self) -> float:
        return self.extent[2] / 2.0

    @property
    def footprint_radius(self) -> float:
        """Radius of the circle that holds the object's footprint on the table [m]."""
        return 0.5 * (self.extent[0] ** 2 + self.extent[1] ** 2) ** 0.5

    @property
    def stackable_top(self) -> bool:
        """True when another object can stand on it (flat, wide top)."""
        return self.cls in ("box",) and min(self.extent[:2]) >= 0.07


CATALOGUE: dict[str, ObjectKind] = {
    k.name: k
    for k in (
        ObjectKind(
            "red-apple", "fruit", "red", "large", "sphere", (0.080, 0.080, 0.080), 0.20, "apple"
        ),
        ObjectKind(
            "green-lime", "fruit", "green", "small", "sphere", (0.052, 0.052, 0.052), 0.07, "lime"
        ),
        ObjectKind(
            "green-apple", "fruit", "green", "large", "sphere", (0.076, 0.076, 0.076), 0.18, "apple"
        ),
        ObjectKind(
            "yellow-lemon",
            "fruit",
            "yellow",
            "small",
            "ellipsoid",
            (0.072, 0.054, 0.054),
            0.10,
            "lemon",
        ),
        ObjectKind(
            "red-cup", "cup", "red", "large", "open-cylinder", (0.090, 0.090, 0.100), 0.12, "mug"
        ),
        ObjectKind(
            "green-cup",
            "cup",
            "green",
            "small",
            "open-cylinder",
            (0.064, 0.064, 0.070),
            0.06,
            "cup",
        ),
        ObjectKind(
            "yellow-cup",
            "cup",
            "yellow",
            "large",
            "open-cylinder",
            (0.086, 0.086, 0.095),
            0.11,
            "cup",
        ),
        ObjectKind(
            "red-box", "box", "red", "large", "box", (0.160, 0.210, 0.060), 0.40, "cracker box"
        ),
        ObjectKind(
            "yellow-box",
            "box",
            "yellow",
            "small",
            "box",
            (0.090, 0.110, 0.035),
            0.12,
            "gelatin box",
        ),
        ObjectKind(
            "green-box", "box", "green", "small", "box", (0.085, 0.120, 0.040), 0.14, "tea box"
        ),
        ObjectKind(
            "red-can", "can", "red", "small", "cylinder", (0.066, 0.066, 0.100), 0.35, "soup can"
        ),
        ObjectKind(
            "yellow-can", "can", "yellow", "large", "cylinder", (0.080, 0.080, 0.130), 0.45, "can"
        ),
    )
}

# the paper's eight: 3 fruit, 3 cups, 2 boxes
PAPER_OBJECTS = (
    "red-apple",
    "green-lime",
    "yellow-lemon",
    "red-cup",
    "green-cup",
    "yellow-cup",
    "red-box",
    "yellow-box",
)


def kind(name: str) -> ObjectKind:
    from tgg_cli.errors import InputError

    try:
        return CATALOGUE[name]
    except KeyError:
        raise InputError(f"unknown object kind {name!r}; known: {', '.join(CATALOGUE)}") from None
