"""Hand labels of items: a CSV with header `item,single_colour[,split][,...]`.

`item` is the item id the builder gives (`<photo>_<label>_<component>`),
`single_colour` is 1 or 0; other columns (e.g. `split`: dev / test) are kept as
strings. The same file overrides the classifier in `build --labels` and measures
it in `measure`.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass, field
from pathlib import Path

from train.realdata.parsing import RealDataError

_TRUE = {"1", "true", "yes", "y"}
_FALSE = {"0", "false", "no", "n"}


@dataclass(frozen=True)
class Label:
    single_colour: bool
    extra: dict = field(default_factory=dict)


def read_labels(path: str | Path) -> dict[str, Label]:
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise RealDataError(f"{path}: cannot read labels file ({e})") from None
    reader = csv.DictReader(text.splitlines())
    for col in ("item", "single_colour"):
        if col not in (reader.fieldnames or []):
            raise RealDataError(f"{path}: missing column {col!r} (header is {reader.fieldnames})")
    labels: dict[str, Label] = {}
    for line, row in enumerate(reader, start=2):
        item = (row["item"] or "").strip()
        value = (row["single_colour"] or "").strip().lower()
        if not item:
            raise RealDataError(f"{path}:{line}: empty 'item'")
        if value in _TRUE:
            single = True
        elif value in _FALSE:
            single = False
        else:
            raise RealDataError(f"{path}:{line}: 'single_colour' must be 1 or 0, got {row['single_colour']!r}")
        if item in labels:
            raise RealDataError(f"{path}:{line}: item {item!r} is labelled twice")
        extra = {k: v for k, v in row.items() if k not in ("item", "single_colour") and k is not None}
        labels[item] = Label(single, extra)
    return labels


def write_labels(path: str | Path, rows: list[tuple[str, bool, str]]) -> None:
    """rows: (item, single_colour, split)."""
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["item", "single_colour", "split"])
        for item, single, split in rows:
            w.writerow([item, int(single), split])
