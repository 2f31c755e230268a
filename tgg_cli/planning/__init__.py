"""tgg planning."""
