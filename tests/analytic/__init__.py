"""Tests of the analytic reference models (SPEC §6)."""
