"""tgg perception."""
