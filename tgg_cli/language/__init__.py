"""tgg language."""
