"""Pipeline stages: each turns a validated config into solver calls and tables."""
