"""Scoring, torch-free: the paper's edge-aware metric, annotation format + schema, auto-annotation
of rendered samples, MIT LMSE, Retinex and trivial baselines, the evaluation runner."""
