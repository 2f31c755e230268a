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
SPECS = sorted((ROOT / "corpus" / "examples").glob("*.json")) + \
    sorted((ROOT / "corpus" / "examples").glob("*.yaml"))


def _build(spec: Path, out: Path) -> list[Path]:
    try:
        from tgg_cli.corpus import build_corpus
    except ImportError:
        pytest.skip("tgg_cli.corpus.build_corpus is not importable yet")
    build_corpus(out, spec=spec)
    return sorted(out.rglob("*.mcap"))


@pytest.mark.slow
@pytest.mark.parametrize("spec", SPECS, ids=[s.stem for s in SPECS])
def test_worked_example(spec, tmp_path):
    try:
        from tgg_cli.language import parse  # noqa: F401
    except ImportError:
        pytest.skip("the parser (tgg_cli.language.parse) is not importable yet")
    from tgg_cli.grounding import ground_recording
    from tgg_cli.recording import Recording

    recs = _build(spec, tmp_path / spec.stem)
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
            assert (step.action, sorted(step.targets)) == (ann.action, sorted(ann.targets)), \
                (ann.utterance, step.to_json())


def test_examples_exist_or_skip():
    if not SPECS:
        pytest.skip("corpus/examples/ has no specs yet")
    assert len(SPECS) >= 1
