"""tgg corpus."""
