"""The fact belief state K (paper §3.1, §3.3.4): Bayes filters over σ(o), persisted as JSON."""

from tgg_cli.knowledge.state import PRIOR, SCHEMA_VERSION, FactState

__all__ = ["PRIOR", "SCHEMA_VERSION", "FactState"]
