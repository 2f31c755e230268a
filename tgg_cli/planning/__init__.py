"""Baxter motion plans: placo IK, timed joint trajectories, MuJoCo simulation.

>>> plan = make_plan("pick-up", [obj], objects)
>>> result = simulate(plan)
"""

from __future__ import annotations

from .plan import ACTIONS, Plan, PlannerConfig, example_objects, example_plan, make_plan
from .robot import link_poses, robot_visual_meshes
from .sim import SimConfig, SimResult, simulate

__all__ = [
    "ACTIONS",
    "Plan",
    "PlannerConfig",
    "SimConfig",
    "SimResult",
    "example_objects",
    "example_plan",
    "link_poses",
    "make_plan",
    "robot_visual_meshes",
    "simulate",
]
