"""Renders: pictures for people (``render.gif``), 50 x 50 embedding captures (``render.capture``).

Both accept any :class:`TrajectoryLike` (an object with ``positions``, ``headings``, ``sensors`` and
``types`` arrays), e.g. the simulator's ``Trajectory`` or arrays loaded from a file.
"""

from swarmatlas.render._input import RenderError, TrajectoryLike, check_trajectory

__all__ = ["RenderError", "TrajectoryLike", "check_trajectory"]
