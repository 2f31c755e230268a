"""tgg — Temporal Grounding Graphs (Paul, Barbu, Felshin, Katz, Roy, IJCAI 2017).

Ground language in the accrued visual and linguistic context of a tabletop robot.
"""

__version__ = "0.1.0"
