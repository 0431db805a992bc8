"""What the ROS 2 tests (test_ros2_*.py) share: a DDS domain of their own per test on loopback,
and the gtsom-nav commands as processes."""

from __future__ import annotations

import itertools
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

#: Domains 1-100; this process's tests take consecutive ones from a start drawn from its pid,
#: so that two test sessions at once are unlikely to meet either.
_DOMAINS = itertools.count((os.getpid() * 37) % 100)


def new_domain() -> int:
    """A ROS_DOMAIN_ID for one test."""
    return next(_DOMAINS) % 100 + 1


def ros_env(domain: int) -> dict[str, str]:
    """The environment of a test's processes: its domain, discovery on this host only."""
    env = dict(os.environ)
    env.update(
        ROS_DOMAIN_ID=str(domain),
        ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST",
        RMW_IMPLEMENTATION="rmw_fastrtps_cpp",
        PYTHONUNBUFFERED="1",
    )
    env.pop("ROS_STATIC_PEERS", None)
    return env


def gtsom_nav(args: list[str], env: dict[str, str], log: Path) -> subprocess.Popen:
    """``gtsom-nav ARGS`` as a process, its output into ``log``."""
    out = open(log, "wb")
    proc = subprocess.Popen(
        [sys.executable, "-m", "gtsom_nav", *args], env=env, stdout=out, stderr=subprocess.STDOUT
    )
    proc.log = log  # type: ignore[attr-defined]
    proc.out = out  # type: ignore[attr-defined]
    return proc


def output(proc: subprocess.Popen) -> str:
    proc.out.flush()  # type: ignore[attr-defined]
    return Path(proc.log).read_text(errors="replace")  # type: ignore[attr-defined]


def finish(proc: subprocess.Popen, timeout: float) -> int:
    """Wait for ``proc`` to end by itself; AssertionError with its output if it does not."""
    try:
        code = proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        stop(proc)
        raise AssertionError(f"did not finish in {timeout} s:\n{output(proc)}") from None
    proc.out.close()  # type: ignore[attr-defined]
    return code


def stop(proc: subprocess.Popen, sig: int = signal.SIGINT, timeout: float = 20) -> int:
    """Send ``sig`` and wait for the end (a kill after ``timeout``)."""
    if proc.poll() is None:
        proc.send_signal(sig)
        try:
            proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
    proc.out.close()  # type: ignore[attr-defined]
    return proc.returncode


def wait_for(condition, timeout: float, what: str, procs=()) -> None:
    """Poll ``condition()`` until true; AssertionError naming ``what`` (and the processes'
    output) after ``timeout`` seconds."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if condition():
            return
        for p in procs:
            if p.poll() is not None:
                raise AssertionError(f"{what}: a process ended early:\n{output(p)}")
        time.sleep(0.05)
    raise AssertionError(f"{what}: not within {timeout} s\n" + "\n".join(output(p) for p in procs))


def rows(path: Path) -> int:
    """Complete rows of an episodes.csv (0 when absent)."""
    if not path.is_file():
        return 0
    text = path.read_text()
    return max(0, text.count("\n") - 1)
