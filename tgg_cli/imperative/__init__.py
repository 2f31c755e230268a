"""tgg imperative."""
