"""Fault injection for the fault-tolerance tests, driven by one environment variable.

CLOTH_RENDER_FAULTS holds a JSON list of rules, e.g.
  [{"at": "sample", "index": 5, "action": "crash"},
   {"at": "pixels", "index": 2, "attempt": 0, "action": "nan"}]
`at` names the hook, the other keys (except `action`, `once_file`) must equal the
hook's arguments. Actions: crash (os._exit), hang (sleep for ever), raise
(InjectedFault), nan (poison the arrays passed in). `once_file` makes a rule fire
only while that file does not exist (it is created when the rule fires), so a
retried shard succeeds. Unset, every hook is a dictionary lookup and nothing else.

Hooks: drape / drape_result (group, attempt; the side process), sample (index, before its
render), pixels (index, attempt), staged (index, after the sample is safe on disk), publish
(shard, in the coordinator: the shard's tar is in place, index.json does not list it yet).
Workers of a Ray node read the rules from that node's environment, so one node can be given
faults the others do not have.
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

import numpy as np

ENV = "CLOTH_RENDER_FAULTS"


class InjectedFault(RuntimeError):
    pass


def _rules() -> list[dict]:
    raw = os.environ.get(ENV)
    if not raw:
        return []
    return json.loads(raw)


def maybe(at: str, passes: dict | None = None, garments: list | None = None, **where) -> None:
    for rule in _rules():
        if rule.get("at") != at:
            continue
        if any(where.get(k) != v for k, v in rule.items() if k not in ("at", "action", "once_file")):
            continue
        once = rule.get("once_file")
        if once:
            if Path(once).exists():
                continue
            Path(once).touch()
        action = rule.get("action", "raise")
        if action == "crash":
            os._exit(17)
        if action == "hang":
            while True:
                time.sleep(60)
        if action == "nan":
            if passes is not None:
                next(iter(passes.values()))[..., 0].flat[0] = np.nan
            if garments is not None:
                garments[0].vertices[0, 0] = np.nan
            continue
        raise InjectedFault(f"injected fault at {at} {where}")
