"""Whole experiments over the factory and the trainer: `python -m train.experiment table1`.

config.py (the experiment YAML), stages.py (render, prepare, real data, train, evaluate:
each resumable and skipped by its outputs), report.py (docs/results.md: tables and figures),
figures.py (loss curves, the qualitative grid).
"""
