"""One root exception for everything tgg raises on bad input.

Nothing below ``tgg_cli.cli`` prints or exits: library code raises a subclass of
:class:`TggError`, and the command line turns it into a one-line message and exit
code 2.
"""

from __future__ import annotations


class TggError(Exception):
    """Root of every error tgg reports to a user (exit code 2 on the command line)."""


class InputError(TggError):
    """A file, folder or argument that cannot be used as given."""


class RecordingError(TggError):
    """A recording (MCAP) that is missing, truncated, corrupt or lacks a needed channel."""


class ParseError(TggError):
    """An utterance outside the grammar."""


class GroundingError(TggError):
    """An utterance that cannot be grounded safely."""


class PlanningError(TggError):
    """A plan that cannot be made (e.g. a target out of reach)."""


class ModelError(TggError):
    """A trained parameter file that is missing or does not match the code."""
