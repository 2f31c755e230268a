"""The default Rerun layout of a tgg recording (entity paths as in :mod:`tgg_cli.viz.rerun_log`)."""

from __future__ import annotations

from typing import Any

import numpy as np

# the 3-D view's default eye: this far from the workspace's centre, per metre of its
# diagonal: from the person's side of the table (+x), to the robot's right (-y) and
# above (+z), so the robot stands behind the table and hides none of it
EYE_OFFSET = np.array([0.95, -0.75, 0.8])


def eye_on(workspace: tuple[np.ndarray, np.ndarray] | None) -> tuple[np.ndarray, np.ndarray] | None:
    """(eye position, look target) for a 3-D view framed on the workspace box, world
    frame (x forward from the robot, y left, z up), or None without a workspace."""
    if workspace is None:
        return None
    lo, hi = (np.asarray(v, dtype=float) for v in workspace)
    target = (lo + hi) / 2.0
    target[2] = lo[2]
    size = max(float(np.linalg.norm(hi - lo)), 0.3)
    return target + EYE_OFFSET * size, target


def default_blueprint(
    workspace: tuple[np.ndarray, np.ndarray] | None = None, t_end: float | None = None
) -> Any:
    """Camera image (detections, tracks) and depth on the left, the 3-D world in the
    middle, utterances and results, the grounding graph, the evidence intervals and
    the fact beliefs on the right.

    workspace : (lo, hi) world box of the objects; the 3-D view's eye looks at it
    t_end : the last time logged [s]; the time-axis views (evidence, beliefs) span
        0..t_end instead of a window around the cursor
    """
    import rerun.blueprint as rrb
    from rerun.blueprint.encodings import TextLogColumn, TimelineColumn

    camera = rrb.Vertical(
        rrb.Spatial2DView(name="camera", origin="world/camera", contents=["world/camera/image/**"]),
        rrb.Spatial2DView(
            name="depth [mm]", origin="world/camera", contents=["world/camera/depth/**"]
        ),
    )
    eye = eye_on(workspace)
    controls = (
        rrb.EyeControls3D(position=eye[0], look_target=eye[1], eye_up=[0, 0, 1])
        if eye is not None
        else None
    )
    # the whole depth image as a cloud shows the floor and the robot's base; the 3-D
    # view has the workspace's cloud (world/cloud) instead
    # (nor the image's 2-D boxes and labels, drawn on the image plane)
    world = rrb.Spatial3DView(
        name="world",
        origin="world",
        contents=[
            "world/**",
            "- world/camera/depth",
            "- world/camera/image/detections/**",
            "- world/camera/image/tracks/**",
        ],
        eye_controls=controls,
    )
    axis = None
    if t_end is not None and t_end > 0:
        axis = rrb.TimeAxis(
            view_range=rrb.TimeRange(
                start=rrb.TimeRangeBoundary.absolute(seconds=0.0),
                end=rrb.TimeRangeBoundary.absolute(seconds=float(t_end)),
            )
        )
    text = rrb.TextLogView(
        name="utterances & grounding",
        origin="/",
        contents=["utterances/**", "grounding/parse/**", "grounding/result/**"],
        columns=rrb.TextLogColumns(
            timeline_columns=[TimelineColumn("time", visible=True)],
            text_log_columns=[
                TextLogColumn("body", visible=True),
                TextLogColumn("entitypath", visible=False),
                TextLogColumn("loglevel", visible=False),
            ],
        ),
    )
    language = rrb.Vertical(
        text,
        rrb.GraphView(name="grounding graph", origin="grounding/graph"),
        rrb.StateTimelineView(name="evidence", origin="evidence", time_view=axis),
        rrb.TimeSeriesView(
            name="fact beliefs P(σ(o))",
            origin="facts",
            axis_x=axis,
            axis_y=rrb.ScalarAxis(range=(0.0, 1.0)),
        ),
        row_shares=[1.0, 1.5, 0.75, 0.9],
    )
    return rrb.Blueprint(
        rrb.Horizontal(camera, world, language, column_shares=[1.25, 1.5, 1.35]),
        rrb.BlueprintPanel(state="collapsed"),
        collapse_panels=False,
    )
