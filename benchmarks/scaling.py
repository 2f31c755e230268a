"""The paper's Table 2, measured: grounding time and stored state as utterances accrue.

    python benchmarks/scaling.py [--quick] [--json] [--plot OUT.png] [--utterances N]

The same run as ``tgg bench scaling`` (see docs/scaling.md): three strategies over
one synthetic tabletop history — no state keeping (re-ground every past
utterance jointly), TGG (facts only, lazy perception), full state keeping (every
perceptual predicate over every object tuple, eagerly).  Prints the table and
the fitted growth; ``--json`` prints one JSON document with ``t``, ``no_state``,
``tgg``, ``full_state`` (each with ``ms`` and ``state_bytes`` per step),
``slopes``, ``checks`` and ``plot``.  ``--quick`` runs 6 utterances, two passes
(well under a minute).
"""

from __future__ import annotations

import sys

from tgg_cli.cli import app

if __name__ == "__main__":
    app(["bench", "scaling", *sys.argv[1:]], prog_name="benchmarks/scaling.py")
