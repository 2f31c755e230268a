"""Plain data types that cross module boundaries.

Every stage exchanges these; they serialise to the JSON channels of a recording
(``tgg.WorldModel``, ``tgg.Detections``, ``tgg.Annotation``, see
docs/recording-format.md).  Positions are in the world frame (Baxter's base:
x forward, y left, z up), metres; times are seconds from the recording's start
unless a name ends in ``_ns``.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any

Vec3 = tuple[float, float, float]

OBJECT_CLASSES = ("fruit", "cup", "box", "can")  # detector object classes
DETECTOR_CLASSES = OBJECT_CLASSES + ("hand",)  # plus the person's hand
OTHER_CLASS = "object"  # anything else on a real table
# every class a detection may carry: the real-camera detector adds OTHER_CLASS (a
# bowl, a bottle); the corpus detector's are DETECTOR_CLASSES
CLASS_NAMES = OBJECT_CLASSES + (OTHER_CLASS, "hand")
COLOURS = ("red", "green", "yellow")  # the corpus's colours
# every colour a detection may name: the corpus's and the other basic colour terms
# (the real-camera detector names all of them; the corpus detector only COLOURS)
COLOUR_NAMES = COLOURS + ("white", "grey", "black", "blue", "orange", "brown", "pink", "purple")
SIZES = ("small", "large")
ROBOT_ACTIONS = ("pick-up", "point", "pack-up", "place")  # PLAN.json / annotation names


@dataclass
class WorldObject:
    """An object symbol with its initial pose, known a priori (paper §2)."""

    id: str  # unique symbol, e.g. "o3"
    cls: str  # one of OBJECT_CLASSES (or another class name for real data)
    colour: str | None  # one of COLOUR_NAMES, or None when unknown
    size: str | None  # one of SIZES, or None when unknown
    position: Vec3  # centre of the object's bounding box, world frame [m]
    extent: Vec3  # full bounding-box size along world x, y, z [m]
    on: str | None = "table"  # id of what it stands on ("table", another object's id) or None
    name: str | None = None  # what people call it ("cracker box", "soup can"), if known

    def to_json(self) -> dict[str, Any]:
        d = asdict(self)
        d["class"] = d.pop("cls")
        d["position"] = list(self.position)
        d["extent"] = list(self.extent)
        if d.get("name") is None:
            d.pop("name", None)
        return d

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> WorldObject:
        """Read an object; ValueError when the id is empty, the position is not 3 finite
        numbers [m] or the extent not 3 finite numbers > 0 [m]."""
        if not isinstance(d, dict):
            raise TypeError(f"an object is a JSON object, got {d!r}")
        oid = str(d["id"]).strip()
        if not oid:
            raise ValueError("an object needs a non-empty id")
        position = _vec3(d["position"], f"object {oid}: position")
        extent = _vec3(d.get("extent", (0.06, 0.06, 0.06)), f"object {oid}: extent")
        if min(extent) <= 0:
            raise ValueError(
                f"object {oid}: extent must be > 0 along x, y and z, got {list(extent)}"
            )
        return cls(
            id=oid,
            cls=str(d.get("class", d.get("cls", "object"))),
            colour=d.get("colour"),
            size=d.get("size"),
            position=position,
            extent=extent,
            on=d.get("on", "table"),
            name=str(d["name"]) if d.get("name") else None,
        )


def _vec3(v: Any, what: str) -> Vec3:
    """Three finite numbers, or ValueError naming ``what``."""
    try:
        out = tuple(float(x) for x in v)
    except (TypeError, ValueError):
        raise ValueError(f"{what} must be 3 numbers [x, y, z], got {v!r}") from None
    if len(out) != 3 or not all(math.isfinite(x) for x in out):
        raise ValueError(f"{what} must be 3 finite numbers [x, y, z], got {v!r}")
    return out  # type: ignore[return-value]


@dataclass
class Detection:
    """One detection in one frame (a sub-window with calibrated probabilities)."""

    box: tuple[float, float, float, float]  # image box x0, y0, x1, y1 [px]
    cls: dict[str, float]  # P(class) over DETECTOR_CLASSES (corpus
    # detector) or CLASS_NAMES (real), sums to 1
    colour: dict[str, float]  # P(colour) over COLOURS or COLOUR_NAMES
    size: dict[str, float]  # P(size) over SIZES
    centre: Vec3  # 3-D centre, world frame [m]
    extent: Vec3  # 3-D extent along world x, y, z [m]
    score: float  # P(this window is an object or the hand)

    def to_json(self) -> dict[str, Any]:
        return {
            "box": [float(v) for v in self.box],
            "class": {k: float(v) for k, v in self.cls.items()},
            "colour": {k: float(v) for k, v in self.colour.items()},
            "size": {k: float(v) for k, v in self.size.items()},
            "centre": [float(v) for v in self.centre],
            "extent": [float(v) for v in self.extent],
            "score": float(self.score),
        }

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> Detection:
        return cls(
            box=tuple(d["box"]),  # type: ignore[arg-type]
            cls=dict(d["class"]),
            colour=dict(d["colour"]),
            size=dict(d["size"]),
            centre=tuple(d["centre"]),  # type: ignore[arg-type]
            extent=tuple(d["extent"]),  # type: ignore[arg-type]
            score=float(d["score"]),
        )


@dataclass
class FrameDetections:
    """All detections of one frame."""

    t: float  # seconds from the recording's start
    detections: list[Detection] = field(default_factory=list)

    def to_json(self) -> dict[str, Any]:
        return {"t": self.t, "detections": [d.to_json() for d in self.detections]}

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> FrameDetections:
        return cls(float(d["t"]), [Detection.from_json(x) for x in d["detections"]])


@dataclass
class Utterance:
    """What a person said (or typed) and when it ended."""

    t: float  # seconds from the recording's start (end of speech)
    text: str
    speaker: str = "person"


@dataclass
class Annotation:
    """Corpus only: the expected robot action for one command."""

    t: float  # time of the command utterance [s]
    utterance: str
    action: str  # one of ROBOT_ACTIONS
    targets: list[str]  # object ids, sorted
    episode: str = ""
    kind: str = ""  # "short" or "long"
    construction: list[str] = field(default_factory=list)  # e.g. ["past-event", "pronoun"]
    destination: Vec3 | None = None

    def to_json(self) -> dict[str, Any]:
        d = asdict(self)
        if self.destination is not None:
            d["destination"] = list(self.destination)
        return d

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> Annotation:
        dest = d.get("destination")
        return cls(
            t=float(d["t"]),
            utterance=str(d["utterance"]),
            action=str(d["action"]),
            targets=[str(x) for x in d["targets"]],
            episode=str(d.get("episode", "")),
            kind=str(d.get("kind", "")),
            construction=list(d.get("construction", [])),
            destination=tuple(dest) if dest is not None else None,  # type: ignore[arg-type]
        )
