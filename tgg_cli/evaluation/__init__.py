"""Evaluation against the paper's corpus figures (§4.2) and its Table 2 scaling."""

from tgg_cli.evaluation.runner import EvalReport, evaluate_corpus, evaluate_episode
from tgg_cli.evaluation.stats import CHANCE, PAPER, wilson_interval

__all__ = [
    "CHANCE",
    "PAPER",
    "EvalReport",
    "evaluate_corpus",
    "evaluate_episode",
    "wilson_interval",
]
