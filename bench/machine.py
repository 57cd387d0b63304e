"""The machine and software a benchmark ran on: CPU, cores, Python, pin/coal versions, git commit."""

from __future__ import annotations

import os
import platform
import socket
import subprocess
import sys
from dataclasses import dataclass
from datetime import datetime
from importlib import metadata
from pathlib import Path

PACKAGES = ("leafwise", "pin", "coal", "numpy")


@dataclass(frozen=True)
class Machine:
    host: str
    started: str  # ISO 8601, local time, to the second
    cpu_model: str
    logical_cpus: int
    usable_cpus: int  # the CPUs this process may run on (sched_getaffinity)
    physical_cores: int | None
    memory_gb: float | None
    python: str
    platform: str
    versions: dict  # distribution name -> version, or "not installed"
    git: str  # "abc1234" or "abc1234 + 3 modified, 2 untracked files", "" outside a git checkout
    load_average: tuple  # (1, 5, 15 min) when the benchmark started

    def lines(self) -> list[str]:
        """The header: one fact a line."""
        cores = f"{self.logical_cpus} logical CPUs ({self.usable_cpus} usable"
        cores += f", {self.physical_cores} physical cores)" if self.physical_cores else ")"
        mem = f", {self.memory_gb:.1f} GB RAM" if self.memory_gb else ""
        soft = ", ".join(f"{name} {v}" for name, v in self.versions.items())
        load = " ".join(f"{x:.2f}" for x in self.load_average)
        return [
            f"host      {self.host}, started {self.started}",
            f"cpu       {self.cpu_model}, {cores}{mem}",
            f"software  Python {self.python} on {self.platform}; {soft}",
            f"source    git {self.git or 'unknown'}",
            f"load avg  {load} (1/5/15 min, at start)",
        ]


def _cpuinfo() -> tuple[str, int | None]:
    """The first `model name` of /proc/cpuinfo and the number of distinct (physical id, core id) pairs."""
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return platform.processor() or "unknown", None
    model, cores, phys = "unknown", set(), "0"
    for line in text.splitlines():
        key, _, value = (part.strip() for part in line.partition(":"))
        if key == "model name" and model == "unknown":
            model = value
        elif key == "physical id":
            phys = value
        elif key == "core id":
            cores.add((phys, value))
    return model, len(cores) or None


def _memory_gb() -> float | None:
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal:"):
                return int(line.split()[1]) / 1024**2  # kB -> GB
    except (OSError, ValueError, IndexError):
        pass
    return None


def _version(name: str) -> str:
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return "not installed"


def git_state(repo: Path) -> str:
    """The short commit of `repo`, with the count of files that differ from it (the numbers hold them)."""

    def git(*args: str) -> str:
        return subprocess.run(
            ["git", "-C", str(repo), *args], capture_output=True, text=True, check=True
        ).stdout

    try:
        commit = git("rev-parse", "--short", "HEAD").strip()
        status = git("status", "--porcelain").splitlines()
    except (OSError, subprocess.CalledProcessError):
        return ""
    untracked = sum(1 for s in status if s.startswith("??"))
    modified = len(status) - untracked
    if not status:
        return commit
    return f"{commit} + {modified} modified, {untracked} untracked files (results depend on the work tree)"


def this_machine(repo: Path) -> Machine:
    model, physical = _cpuinfo()
    usable = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1
    return Machine(
        host=socket.gethostname(),
        started=datetime.now().isoformat(timespec="seconds"),
        cpu_model=model,
        logical_cpus=os.cpu_count() or 1,
        usable_cpus=usable,
        physical_cores=physical,
        memory_gb=_memory_gb(),
        python=sys.version.split()[0],
        platform=f"{platform.system()} {platform.release()} {platform.machine()}",
        versions={name: _version(name) for name in PACKAGES},
        git=git_state(repo),
        load_average=os.getloadavg() if hasattr(os, "getloadavg") else (0.0, 0.0, 0.0),
    )
