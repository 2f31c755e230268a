"""tgg knowledge."""
