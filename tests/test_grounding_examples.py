"""The paper's five worked examples (Fig. 4 a-e) as corpus recordings, grounded end to end.

Each spec in corpus/examples/ is built with the corpus module (MuJoCo rendering,
annotation of the expected action); ``ground_recording`` must reproduce the
annotated action and targets of every command, with the real parser, sentence
tracker, fact state and DCG.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from tgg_cli.errors import ModelError

ROOT = Path(__file__).resolve().parent.parent
SPECS = sorted((ROOT / "corpus" / "examples").glob("*.json")) + sorted(
    (ROOT / "corpus" / "examples").glob("*.yaml")
)


_BUILT: dict[Path, list[Path]] = {}

# Example (a) stands a box on the cracker box: the detector must see two boxes (the
# stacked-object split, tgg_cli.perception.stacking), so "on the table" picks the lower.


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """Build each example spec once for the module: spec -> (corpus dir, recordings)."""

    def build(spec: Path) -> tuple[Path, list[Path]]:
        try:
            from tgg_cli.corpus import build_corpus
        except ImportError:
            pytest.skip("tgg_cli.corpus.build_corpus is not importable yet")
        out = tmp_path_factory.getbasetemp() / "examples" / spec.stem
        if spec not in _BUILT:
            build_corpus(out, spec=spec, progress=False)
            _BUILT[spec] = sorted((out / "episodes").glob("*.mcap"))
        return out, _BUILT[spec]

    return build


@pytest.mark.slow
@pytest.mark.parametrize("spec", SPECS, ids=[s.stem for s in SPECS])
def test_worked_example(spec, built):
    try:
        from tgg_cli.language import parse  # noqa: F401
    except ImportError:
        pytest.skip("the parser (tgg_cli.language.parse) is not importable yet")
    from tgg_cli.grounding import ground_recording
    from tgg_cli.recording import Recording

    _, recs = built(spec)
    assert recs, f"{spec} built no recording"
    for rec_path in recs:
        try:
            report = ground_recording(rec_path)
        except ModelError as e:
            if "detector" not in str(e):
                raise
            pytest.skip(f"no detector model yet: {e}")
        by_t = {round(s.t, 2): s for s in report.steps}
        for ann in Recording(rec_path).annotations():
            step = by_t[round(ann.t, 2)]
            assert step.status == "ok", (ann.utterance, step.to_json())
            assert (step.action, sorted(step.targets)) == (ann.action, sorted(ann.targets)), (
                ann.utterance,
                step.to_json(),
            )


def test_examples_exist_or_skip():
    if not SPECS:
        pytest.skip("corpus/examples/ has no specs yet")
    assert len(SPECS) >= 1


# -- the same recordings with perfect perception: detections from the corpus labels ------
# Example (a) hinges on the sentence tracker's On(x, table) telling the box on the table
# from the box standing on it; while it does not (0.58 vs 0.42 today), the filter must
# answer safely ("ambiguous"), never with the wrong box.
NEEDS_TRACKER_RELATION = {"a_cracker_box_snack"}


def _soft(keys, true, p=0.8):
    if true not in keys:
        return {k: 1.0 / len(keys) for k in keys}
    return {k: (p if k == true else (1.0 - p) / (len(keys) - 1)) for k in keys}


def _label_detections(rec, labels):
    """Per-frame detections built from the renderer's ground truth (visible objects, hand)."""
    import numpy as np

    from tgg_cli.recording.types import (
        COLOURS,
        DETECTOR_CLASSES,
        SIZES,
        Detection,
        FrameDetections,
    )

    world = {o.id: o for o in rec.world_model()}
    frames = []
    for k, t in enumerate(labels.t):
        dets = []
        for oid in labels.object_ids:
            if labels.visible_fraction[oid][k] < 0.3:
                continue
            o = world[oid]
            dets.append(
                Detection(
                    tuple(float(x) for x in np.nan_to_num(labels.boxes[oid][k])),
                    _soft(DETECTOR_CLASSES, o.cls),
                    _soft(COLOURS, o.colour),
                    _soft(SIZES, o.size),
                    tuple(float(x) for x in labels.positions[oid][k]),
                    tuple(float(x) for x in labels.extents[oid]),
                    0.9,
                )
            )
        if np.isfinite(labels.hand[k]).all():
            dets.append(
                Detection(
                    tuple(float(x) for x in np.nan_to_num(labels.boxes["hand"][k])),
                    _soft(DETECTOR_CLASSES, "hand"),
                    _soft(COLOURS, None),
                    _soft(SIZES, None),
                    tuple(float(x) for x in labels.hand[k]),
                    (0.09, 0.08, 0.05),
                    0.9,
                )
            )
        frames.append(FrameDetections(float(t), dets))
    return frames


@pytest.mark.slow
@pytest.mark.parametrize("spec", SPECS, ids=[s.stem for s in SPECS])
def test_worked_example_with_perfect_perception(spec, built, tmp_path):
    from tgg_cli.grounding import ground_recording
    from tgg_cli.recording import Recording, copy_with_detections

    try:
        from tgg_cli.corpus.build import load_labels
    except ImportError:
        pytest.skip("tgg_cli.corpus is not importable yet")
    out, recs = built(spec)
    assert recs
    for rec_path in recs:
        rec = Recording(rec_path)
        cached = copy_with_detections(
            rec, tmp_path / "cached.mcap", _label_detections(rec, load_labels(out, rec_path.stem))
        )
        report = ground_recording(cached)
        by_t = {round(s.t, 2): s for s in report.steps}
        for ann in Recording(cached).annotations():
            step = by_t[round(ann.t, 2)]
            if spec.stem in NEEDS_TRACKER_RELATION and step.status != "ok":
                assert step.status == "ambiguous" and step.question and not step.targets
                continue
            assert step.status == "ok", (ann.utterance, step.to_json())
            assert (step.action, sorted(step.targets)) == (ann.action, sorted(ann.targets))
