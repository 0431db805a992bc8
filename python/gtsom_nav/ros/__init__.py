"""gtsom-nav over ROS 2 (the ``ros2`` extra: rclpy and the message packages from PyPI).

- :mod:`gtsom_nav.ros.node`: the agent as a node on a live robot (``gtsom-nav ros learn``,
  ``gtsom-nav ros act``), a thin layer over the Agent the CLI runs;
- :mod:`gtsom_nav.ros.sim`: the Box2D world as a ROS 2 robot (``gtsom-nav sim --ros``);
- :mod:`gtsom_nav.ros.session`: the node's run folder, as ``gtsom-nav run`` writes it;
- :mod:`gtsom_nav.ros.messages`: between messages and the agent's structs.

Nothing here imports rclpy at import time: the CLI names the extra when it is missing.
See docs/ros2.md.
"""
