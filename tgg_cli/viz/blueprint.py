"""The default Rerun layout of a tgg recording (entity paths as in :mod:`tgg_cli.viz.rerun_log`)."""

from __future__ import annotations

from typing import Any


def default_blueprint() -> Any:
    """Camera image with detections and depth on the left, the 3-D world in the middle,
    utterances + parse, the grounding graph and the fact beliefs on the right."""
    import rerun.blueprint as rrb

    camera = rrb.Vertical(
        rrb.Spatial2DView(name="camera", origin="world/camera",
                          contents=["world/camera/image/**"]),
        rrb.Spatial2DView(name="depth", origin="world/camera",
                          contents=["world/camera/depth/**"]),
    )
    world = rrb.Spatial3DView(name="world", origin="world")
    language = rrb.Vertical(
        rrb.TextLogView(name="utterances & parse", origin="/",
                        contents=["utterances/**", "grounding/parse/**"]),
        rrb.GraphView(name="grounding graph", origin="grounding/graph"),
        rrb.TimeSeriesView(name="fact beliefs P(σ(o))", origin="facts",
                           axis_y=rrb.ScalarAxis(range=(0.0, 1.0))),
        row_shares=[1.0, 1.5, 1.0],
    )
    return rrb.Blueprint(
        rrb.Horizontal(camera, world, language, column_shares=[1.0, 1.6, 1.2]),
        collapse_panels=False,
    )
