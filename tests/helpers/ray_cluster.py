"""A real Ray cluster on 127.0.0.1: `ray start --head` plus worker nodes, each its own process tree.

Each node is a `ray start --block` process (own --num-cpus, own --temp-dir, own ports) whose
descendants are that node's raylet, agents and worker processes, so a node can be lost the
way a machine is lost: SIGKILL of every one of its processes at once. Processes are found
and ended by pid through /proc (only the ones these nodes started), never with `ray stop`,
which would end every Ray process on the machine, other test runs' included.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from tests.helpers.generate_helpers import ROOT

RAY = str(Path(sys.executable).with_name("ray"))
START_TIMEOUT_S = 180
# The head notices a dead node after ~3 missed 1 s health checks instead of the default ~30 s.
HEAD_ENV = {"RAY_health_check_period_ms": "1000", "RAY_health_check_timeout_ms": "1000",
            "RAY_health_check_failure_threshold": "3", "RAY_health_check_initial_delay_ms": "1000"}


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def descendants(pid: int) -> list[int]:
    """pid and every process below it (children found through /proc/<pid>/task/*/children)."""
    out, todo = [], [pid]
    while todo:
        p = todo.pop()
        out.append(p)
        for task in Path(f"/proc/{p}/task").glob("*"):
            try:
                todo += [int(c) for c in (task / "children").read_text().split()]
            except OSError:
                pass
    return out


def comm(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/comm").read_text().strip()
    except OSError:
        return ""


def alive(pid: int) -> bool:
    """Running, not a zombie (a killed node's orphans wait for init to reap them)."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] not in ("Z", "X")
    except (OSError, IndexError):
        return False


def kill_tree(pid: int) -> list[int]:
    """SIGKILL pid and all below it at once; return them once none runs any more."""
    pids = descendants(pid)
    for p in pids:
        try:
            os.kill(p, signal.SIGKILL)
        except ProcessLookupError:
            pass
    deadline = time.monotonic() + 60      # SIGKILL is delivered asynchronously
    while any(alive(p) for p in pids) and time.monotonic() < deadline:
        time.sleep(0.1)
    return pids


@dataclass
class Node:
    name: str
    proc: subprocess.Popen
    temp_dir: Path
    log: Path
    node_manager_port: int

    def processes(self) -> list[int]:
        return descendants(self.proc.pid)


@dataclass
class LocalCluster:
    env: dict = field(default_factory=lambda: dict(os.environ, PYTHONPATH=str(ROOT), RAY_USAGE_STATS_ENABLED="0"))
    nodes: list[Node] = field(default_factory=list)
    port: int = 0

    @property
    def address(self) -> str:
        return f"127.0.0.1:{self.port}"

    def _ports(self, node_manager_port: int) -> list[str]:
        base = free_port()
        return ["--node-manager-port", str(node_manager_port), "--object-manager-port", str(free_port()),
                "--dashboard-agent-listen-port", str(free_port()), "--dashboard-agent-grpc-port", str(free_port()),
                "--runtime-env-agent-port", str(free_port()), "--metrics-export-port", str(free_port()),
                "--min-worker-port", str(base), "--max-worker-port", str(min(base + 40, 65535))]

    def _start(self, name: str, args: list[str], env_extra: dict) -> Node:
        temp = Path(tempfile.mkdtemp(prefix=f"ray-{name}-", dir="/tmp"))   # short: Ray's socket paths
        log = temp / "start.log"
        nm_port = free_port()
        cmd = ["nice", "-n", "19", RAY, "start", "--block", "--node-ip-address", "127.0.0.1",
               "--temp-dir", str(temp), "--object-store-memory", str(100 * 2 ** 20), "--disable-usage-stats",
               *self._ports(nm_port), *args]
        with open(log, "w") as f:
            proc = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT, env={**self.env, **env_extra},
                                    start_new_session=True)
        node = Node(name, proc, temp, log, nm_port)
        self.nodes.append(node)
        deadline = time.monotonic() + START_TIMEOUT_S
        while "Ray runtime started" not in log.read_text():
            if proc.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError(f"ray node {name} did not start:\n{log.read_text()[-3000:]}")
            time.sleep(0.5)
        return node

    def start_head(self, num_cpus: int) -> Node:
        self.port = free_port()
        return self._start("head", ["--head", "--port", str(self.port), "--num-cpus", str(num_cpus),
                                    "--include-dashboard", "false", "--dashboard-port", str(free_port()),
                                    "--ray-client-server-port", str(free_port())], HEAD_ENV)

    def add_node(self, name: str, num_cpus: int, env_extra: dict | None = None) -> Node:
        return self._start(name, ["--address", self.address, "--num-cpus", str(num_cpus)], env_extra or {})

    def node_ids(self) -> dict[str, tuple[str, bool]]:
        """Node name -> (Ray node id, alive), as the cluster sees it (asked by a throw-away driver)."""
        code = ("import json, ray; ray.init(address=%r, log_to_driver=False); "
                "print(json.dumps({n['NodeManagerPort']: [n['NodeID'], n['Alive']] for n in ray.nodes()}))"
                % self.address)
        r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=self.env, timeout=120)
        seen = json.loads(r.stdout.strip().splitlines()[-1])
        return {n.name: tuple(seen[str(n.node_manager_port)]) for n in self.nodes if str(n.node_manager_port) in seen}

    def kill(self, node: Node) -> dict[int, str]:
        """Lose the node like a machine: SIGKILL its raylet, its workers and the rest, at once.
        Returns what was killed, pid -> process name (raylet, ray::_ray_shard, ...)."""
        names = {p: comm(p) for p in node.processes()}
        kill_tree(node.proc.pid)
        node.proc.wait(timeout=60)
        return names

    def stop(self) -> None:
        for node in self.nodes:
            kill_tree(node.proc.pid)
            try:
                node.proc.wait(timeout=60)
            except subprocess.TimeoutExpired:
                pass
            shutil.rmtree(node.temp_dir, ignore_errors=True)
