"""One step of the velocity command's rate limiter, shared by training and evaluation.

``urma train --reward-command-slew`` (env/task.py: the copy of the command the tracking reward
follows) and ``urma eval|render|export --command-slew`` (evaluate/command_rate.py: the command
the policy is fed) limit a command's rate with this one function, so the two cannot drift
apart. It imports nothing: the array module comes in as ``xp`` (numpy or jax.numpy), and
evaluate/command_rate.py stays free of the env package (and so of MuJoCo).
"""

from __future__ import annotations


def slew_toward(xp, current, target, max_step):
    """``current`` moved toward ``target`` by at most ``max_step`` per component (a rate
    limiter's one step; ``max_step`` = rate * dt)."""
    return current + xp.clip(target - current, -max_step, max_step)
