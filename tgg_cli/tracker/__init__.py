"""The sentence tracker: joint tracking and event recognition (paper §3.3.2).

``SentenceTracker.load().ground(frames, predicates, world, window=...)`` finds
which object symbols the variables of a declarative form refer to, by tracking
and recognising the described event together over the accrued detections.
"""

from tgg_cli.tracker.lattice import DetectionLattice
from tgg_cli.tracker.model import SentenceTracker, TrackerResult
from tgg_cli.tracker.predicates import ACTIONS, EventHMM

__all__ = ["ACTIONS", "DetectionLattice", "EventHMM", "SentenceTracker", "TrackerResult"]
