"""Shared fixtures.  Factory fixtures build tiny synthetic inputs on the fly."""

from __future__ import annotations

import os

os.environ.setdefault("MUJOCO_GL", "egl")
