"""tgg viz."""
