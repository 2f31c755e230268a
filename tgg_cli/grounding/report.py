"""What the grounding filter says about each utterance: steps, statuses, the report.

A :class:`GroundingStep` is the outcome of one utterance.  Its ``status`` is one of
:data:`STATUSES`; every status but ``ok`` carries a one-sentence ``message`` (the
reason) and, where there is any, its evidence (the frames, the candidate tracks'
scores, the fact beliefs that decided it).  A grounded command carries its typed
:class:`~tgg_cli.planning.Plan`; files are written only at the command-line edge.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from tgg_cli.planning import Plan
    from tgg_cli.recording.types import FrameDetections

STATUSES = frozenset({"ok", "ambiguous", "no-referent", "not-understood"})
REFUSALS = STATUSES - {"ok"}


@dataclass
class GroundingStep:
    """The outcome of one utterance."""

    t: float
    utterance: str
    mood: str | None  # "imperative" | "declarative" | None (not parsed)
    status: str  # one of STATUSES
    action: str | None = None  # commands: "pick-up" | "point" | "pack-up" | "place"
    targets: list[str] = field(default_factory=list)
    destination: str | None = None  # "region:table" | "region:bin" | "region:on:o2"
    confidence: float | None = None
    runner_up: dict[str, Any] | None = None
    evidence: dict[str, Any] | None = None  # {"t0", "t1", "source", ...}: what decided it
    question: str | None = None  # status "ambiguous": what to ask the person
    message: str | None = None  # why not ok, in one sentence
    facts: list[dict[str, Any]] = field(default_factory=list)  # K updates of this step
    referents: dict[str, dict[str, float]] = field(default_factory=dict)
    pending: bool = False  # a future-tense statement not yet resolved
    resolved_at: float | None = None
    plan: Plan | None = None  # the Baxter plan of a grounded command
    plan_file: str | None = None  # where the CLI wrote it (PLAN.json), if it did
    plan_error: str | None = None
    graph: dict[str, Any] | None = None  # the DCG's grounding graph (for the viz)
    # the sentence tracker's tracks (for the viz): variable -> [(t, detection index in
    # that frame, or None when unseen)] over the window it read
    tracks: dict[str, list[tuple[float, int | None]]] = field(default_factory=dict)
    skipped: list[str] = field(default_factory=list)  # words the parser dropped or skipped

    def refuse(
        self,
        status: str,
        message: str,
        question: str | None = None,
        evidence: dict[str, Any] | None = None,
    ) -> None:
        """Mark the step refused (``ambiguous`` / ``no-referent`` / ``not-understood``)."""
        if status not in REFUSALS:
            raise ValueError(f"not a refusal status: {status!r}")
        self.status, self.message = status, message
        if question is not None:
            self.question = question
        if evidence:
            self.evidence = {**(self.evidence or {}), **evidence}
        self.targets, self.plan = [], None

    def to_json(self, *, graph: bool = False) -> dict[str, Any]:
        d: dict[str, Any] = {
            "t": round(self.t, 3),
            "utterance": self.utterance,
            "mood": self.mood,
            "status": self.status,
        }
        if self.mood == "imperative":
            d.update(
                action=self.action,
                targets=list(self.targets),
                destination=self.destination,
                confidence=None if self.confidence is None else round(self.confidence, 4),
                runner_up=self.runner_up,
                evidence=self.evidence,
                planned=self.plan is not None,
                plan=self.plan_file,
            )
            if self.plan_error:
                d["plan_error"] = self.plan_error
        elif self.evidence is not None:
            d["evidence"] = self.evidence
        if self.question:
            d["question"] = self.question
        if self.skipped:
            d["skipped"] = list(self.skipped)
        if self.message:
            d["message"] = self.message
        if self.facts:
            d["facts"] = self.facts
        if self.pending or self.resolved_at is not None:
            d["pending"] = self.pending
            d["resolved_at"] = self.resolved_at
        d["referents"] = {
            v: {o: round(p, 4) for o, p in r.items()} for v, r in self.referents.items()
        }
        if graph and self.graph is not None:
            d["graph"] = self.graph
        return d


@dataclass
class GroundingReport:
    """Every step of a run, and the fact state K after it."""

    steps: list[GroundingStep]
    facts: dict[str, dict[str, float]]
    # the detections Z_0:T the steps were grounded on, in time order (for the viz; not
    # in --json): a step's ``tracks`` index into these frames' detections
    frames: list[FrameDetections] = field(default_factory=list)

    def to_json(self, *, graph: bool = False) -> dict[str, Any]:
        return {
            "steps": [s.to_json(graph=graph) for s in self.steps],
            "facts": {f: {o: round(b, 4) for o, b in t.items()} for f, t in self.facts.items()},
        }

    def write_plans(self, folder: str | Path) -> list[Path]:
        """Write each planned step's PLAN.json into ``folder``; returns the paths."""
        from tgg_cli.atomic import write_json_atomic

        folder = Path(folder)
        folder.mkdir(parents=True, exist_ok=True)
        out: list[Path] = []
        for i, s in enumerate(self.steps):
            if s.plan is None:
                continue
            path = folder / f"PLAN_{i:03d}_{s.t:07.2f}.json"
            write_json_atomic(path, s.plan.to_json(), indent=2)
            s.plan_file = str(path)
            out.append(path)
        return out
