"""Shared test helpers (test doubles and fixture builders)."""
