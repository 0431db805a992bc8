"""rclpy for our commands: the import that names the extra, a context per command, and the
spin loop that takes Ctrl-C between callbacks."""

from __future__ import annotations

from typing import Any

__all__ = ["EXTRA_HINT", "init", "require_rclpy", "spin"]

EXTRA_HINT = "pip install 'gtsom-nav[ros2]' (CPython 3.11)"


def require_rclpy() -> Any:
    """The rclpy module, or ImportError naming the extra that installs it."""
    try:
        import rclpy
    except ImportError as e:
        raise ImportError(
            f"the ROS 2 node needs rclpy and the message packages: {EXTRA_HINT}"
        ) from e
    return rclpy


def spin(rclpy: Any, context: Any, nodes: list[Any], done: Any = lambda: False) -> None:
    """Spin ``nodes`` (ours: each has ``.node``) until ``done()`` or Ctrl-C. A Ctrl-C (SIGINT)
    is taken between callbacks, never inside one (an episode's row and its checkpoint are
    written together), then raised as KeyboardInterrupt once the nodes are destroyed."""
    import signal

    from rclpy.executors import SingleThreadedExecutor

    interrupted: list[int] = []
    previous = signal.signal(signal.SIGINT, lambda number, frame: interrupted.append(number))
    executor = SingleThreadedExecutor(context=context)
    for n in nodes:
        executor.add_node(n.node)
    try:
        while context.ok() and not done() and not interrupted:
            executor.spin_once(timeout_sec=0.1)
    finally:
        signal.signal(signal.SIGINT, previous)
        for n in nodes:
            n.destroy()
        executor.shutdown()
    if interrupted:
        raise KeyboardInterrupt


def init(rclpy: Any, ros_args: list[str]) -> Any:
    from rclpy.signals import SignalHandlerOptions

    context = rclpy.context.Context()
    args = ["gtsom-nav", "--ros-args", *ros_args] if ros_args else ["gtsom-nav"]
    rclpy.init(args=args, context=context, signal_handler_options=SignalHandlerOptions.NO)
    return context
