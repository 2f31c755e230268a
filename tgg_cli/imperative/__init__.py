"""Imperative grounding: the Distributed Correspondence Graph (paper §3.3.3).

Public API: :class:`DCG` (``DCG.load(path=None)``, ``dcg.ground(clause, world,
referents, beam=8)``), :class:`ImperativeGrounding`, and
:func:`tgg_cli.imperative.training.train_dcg`.
"""

from tgg_cli.imperative.dcg import DCG, ImperativeGrounding
from tgg_cli.imperative.symbols import ACTION_NAMES, Symbol

__all__ = ["ACTION_NAMES", "DCG", "ImperativeGrounding", "Symbol"]
