"""Tests of the analytic reference models (docs/theory.md §6)."""
