"""The experiment YAML (pipelines/experiments/*.yaml) as validated dataclasses.

Paths are relative to the project root unless absolute. `--paper` applies the file's
`paper:` list of `key=value` overrides (the paper's scale) before validation, so one file
defines both scales and every setting once.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

from cloth_render import configio
from cloth_render.configio import ConfigError, bounded

PROJECT_ROOT = Path(__file__).resolve().parents[2]
EXPERIMENT_DIR = PROJECT_ROOT / "pipelines" / "experiments"


@dataclass(frozen=True)
class Split:
    n: int = bounded(32, 1)
    seed: int = 0


@dataclass(frozen=True)
class RenderSection:
    config: str = "pipelines/clointrinsics.yaml"
    resolution: int = bounded(256, 16, 8192)
    samples: int = bounded(32, 1, 65536)
    renders_per_drape: int = bounded(8, 1, 10_000)
    shard_size: int = bounded(32, 1, 100_000)
    set: tuple[str, ...] = ()                 # extra cloth_render.generate --set overrides
    splits: dict[str, Split] = field(default_factory=lambda: {"train": Split(128, 101), "val": Split(32, 202),
                                                              "test": Split(32, 303)})

    def __post_init__(self):
        missing = {"train", "val", "test"} - set(self.splits)
        if missing:
            raise ValueError(f"render.splits needs train, val and test (missing: {sorted(missing)})")
        seeds = [s.seed for s in self.splits.values()]
        if len(set(seeds)) != len(seeds):
            raise ValueError(f"render.splits: every split needs its own seed, got {seeds}")


@dataclass(frozen=True)
class RealSection:
    source: str = "ccp:../shared/data/ccp"
    labels: Optional[str] = "train/realdata/labels/ccp_single_colour.csv"
    train_photos: str = "0001-0450"
    val_photos: str = "0451-0500"
    test_photos: str = "0501-0700"
    min_area: int = bounded(2000, 1)          # items smaller than this many pixels are dropped (550 px photos)


@dataclass(frozen=True)
class Variant:
    """A recipe change to try: trained like `model` (one of train.models) with `set` on top of
    train.set, and scored against it on the real validation photos (train/experiments/variants.py)."""
    model: str = "clothinnet"
    set: tuple[str, ...] = ()


@dataclass(frozen=True)
class TrainSection:
    models: tuple[str, ...] = ("unet-clo", "unet-clo-ad", "clothinnet")
    steps: int = bounded(800, 1)
    threads: int = bounded(2, 0, 1024)        # torch threads (0: torch's default)
    set: tuple[str, ...] = ()                 # train.fit --set overrides, the same for every model
    # keep a checkpoint every keep_every steps and score them on the validation photos (the curves
    # stage, train.experiments.curves): where F_R and F_S stop rising sets the training length. 0: no curves
    keep_every: int = bounded(0, 0)
    variants: dict[str, Variant] = field(default_factory=dict)

    def __post_init__(self):
        for name, v in self.variants.items():
            if name in self.models:
                raise ValueError(f"train.variants.{name}: the name of a model in train.models; give the variant its own")
            if v.model not in self.models:
                raise ValueError(f"train.variants.{name}.model: {v.model!r} is not in train.models {list(self.models)}")


@dataclass(frozen=True)
class EvaluateSection:
    baselines: tuple[str, ...] = ("retinex", "retinex-color", "zhao", "image-as-R", "grey-as-S")
    mit: Optional[str] = "../shared/data/mit_intrinsic"
    # Models run at most at this size (longer side) on real photos; null: the candidate with the best
    # mean (F_R + F_S) / 2 of the trained models on the real VALIDATION photos (never the test set).
    max_side: Optional[int] = None
    max_side_candidates: tuple[int, ...] = (128, 256, 512)
    validation_tables: bool = False       # also score every method on the validation sets
    limit: Optional[int] = None


@dataclass(frozen=True)
class ReportSection:
    qualitative: int = bounded(6, 1, 50)


@dataclass(frozen=True)
class ExperimentConfig:
    render: RenderSection = field(default_factory=RenderSection)
    cache_size: int = bounded(80, 16, 8192)
    real: RealSection = field(default_factory=RealSection)
    train: TrainSection = field(default_factory=TrainSection)
    evaluate: EvaluateSection = field(default_factory=EvaluateSection)
    report: ReportSection = field(default_factory=ReportSection)
    paper: tuple[str, ...] = ()               # overrides applied by --paper

    @staticmethod
    def resolve(path: str | Path) -> Path:
        p = Path(path)
        return p if p.is_absolute() else PROJECT_ROOT / p


def resolve_path(name: str | Path) -> Path:
    """A YAML path, or a bare name of pipelines/experiments/<name>.yaml."""
    p = Path(name)
    if p.suffix in (".yaml", ".yml") or p.exists():
        return p
    return EXPERIMENT_DIR / f"{name}.yaml"


def load(name: str | Path, paper: bool = False, overrides: list[str] = ()) -> ExperimentConfig:
    path = resolve_path(name)
    data = configio.load_yaml(path) or {}
    if not isinstance(data, dict):
        raise ConfigError(path, "", "expected a mapping at the top level")
    data = copy.deepcopy(data)
    extra = list(data.get("paper") or []) if paper else []
    configio.apply_overrides(data, extra + list(overrides))
    source = f"{path}{' (paper scale)' if paper else ''}{' (with --set overrides)' if overrides else ''}"
    return configio.from_dict(ExperimentConfig, data, source)
