"""What a reader may use of a run directory, also while a generate run is still writing it.

A shard is *published* once it is listed in index.json. The coordinator lists it only after
the worker's atomic rename, so a published shard is always complete; a shard file that is on
disk but not yet listed (the instant between rename and index update, or a coordinator that
died there) is not used by readers. Temporary files (`.shard-*.tmp-PID`) never match
`shard-*.tar`. The run's plan (index.json "planned", written at run start) says how many
shards are still to come, and runlock.holder() whether a run is writing them right now.
validate, preview and train.fit read through `progress()` and print its `note()`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from cloth_render.dataset import runlock, shards


@dataclass(frozen=True)
class Progress:
    root: Path
    published: tuple[Path, ...]     # listed in index.json and on disk, in shard order
    unlisted: tuple[str, ...]       # shard files on disk that index.json does not list (yet)
    planned: int | None             # shards the run plans, when the index says
    writer: runlock.Holder | None   # the generate run writing the directory now, if any

    @property
    def missing(self) -> int:
        return max(0, self.planned - len(self.published)) if self.planned is not None else 0

    def note(self) -> str | None:
        """One line for the reader's output when the run is not complete, else None."""
        if self.writer is None and not self.missing:
            return None
        have = f"{len(self.published)} of {self.planned}" if self.planned is not None else f"{len(self.published)}"
        if self.writer is not None:
            return (f"{self.root}: a generate run is writing it ({self.writer}): {have} shards published, "
                    f"{self.missing} still missing; only the published ones are read")
        return (f"{self.root}: incomplete run: {have} shards published, {self.missing} missing "
                f"(no generate run is writing it: run the same generate command again to finish it)")


def progress(root: Path) -> Progress:
    """The published view of `root` (raises shards.ShardError when index.json is unreadable)."""
    root = Path(root)
    index = shards.load_index(root)
    on_disk = {p.name: p for p in shards.shard_paths(root)}
    listed = index.get("shards", {})
    published = tuple(on_disk[name] for name in sorted(listed) if name in on_disk)
    unlisted = tuple(sorted(set(on_disk) - set(listed)))
    planned = index.get("planned", {}).get("n_shards")
    return Progress(root, published, unlisted, planned, runlock.holder(root))
