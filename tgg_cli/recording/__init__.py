"""tgg recording."""
