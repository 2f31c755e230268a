"""Rerun visualisation of a tgg run — the only package in tgg that imports rerun.

``RerunLog`` imports rerun when constructed, so ``import tgg_cli.viz`` stays cheap.
See docs/viz.md for the entity paths and the default layout.
"""

from tgg_cli.viz.grounding_graph import GraphLayout, layout_grounding_graph
from tgg_cli.viz.rerun_log import (
    RerunLog,
    detection_label,
    object_label,
    rrd_column,
    rrd_entity_paths,
)

__all__ = [
    "GraphLayout",
    "RerunLog",
    "detection_label",
    "layout_grounding_graph",
    "object_label",
    "rrd_column",
    "rrd_entity_paths",
]
