"""The evaluation corpus: a MuJoCo tabletop, a scripted person, RGB-D recordings (paper §4.2).

>>> index = build_corpus("recordings/corpus", seed=0)     # doctest: +SKIP
>>> doc = load_index("recordings/corpus")                 # doctest: +SKIP
>>> labels = load_labels("recordings/corpus", "c001")     # doctest: +SKIP

See docs/corpus.md for the scene, the spec format and the on-disk form.
"""

import os as _os

_os.environ.setdefault("MUJOCO_GL", "egl")

from tgg_cli.corpus.build import (  # noqa: E402
    DEFAULT_DIR,
    build_corpus,
    check_corpus,
    dry_run,
    export_spec,
    load_index,
    load_labels,
    plan,
)
from tgg_cli.corpus.labels import Labels  # noqa: E402
from tgg_cli.corpus.spec import EpisodeSpec, load_spec  # noqa: E402

__all__ = [
    "DEFAULT_DIR",
    "EpisodeSpec",
    "Labels",
    "build_corpus",
    "check_corpus",
    "dry_run",
    "export_spec",
    "load_index",
    "load_labels",
    "load_spec",
    "plan",
]
