"""Temporal grounding (paper §3): the filter that ties the factors together.

One module an idea: :mod:`.report` (steps, statuses), :mod:`.referents` (from a
clause and the evidence to candidate distributions), :mod:`.discourse`
(antecedents, pending future statements), :mod:`.safety` (null hypothesis,
ambiguity, the question or reason), :mod:`.follower` (where the objects are now),
:mod:`.filter` (the per-utterance step).
"""

from tgg_cli.grounding.filter import TemporalGrounder, ground_recording
from tgg_cli.grounding.follower import ObjectFollower, object_states, objects_at
from tgg_cli.grounding.report import REFUSALS, STATUSES, GroundingReport, GroundingStep

__all__ = [
    "REFUSALS",
    "STATUSES",
    "GroundingReport",
    "GroundingStep",
    "ObjectFollower",
    "TemporalGrounder",
    "ground_recording",
    "object_states",
    "objects_at",
]
