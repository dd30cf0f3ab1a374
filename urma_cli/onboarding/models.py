"""The structure being onboarded as models in memory, for the steps that measure it.

The nominal-pose steps (:func:`.pose.leg_stance`, :func:`.balance.centre_com`), the description
of an MJCF source (:func:`.kinematics.describe`) and the gravity floor on kp (the feed-forward of
:mod:`urma_cli.physics.statics`) need MuJoCo's or Pinocchio's model of the structure as it stands
at that step. Both are built here from :func:`.mjcf_out.write_mjcf`'s text, without its mesh
geoms, in memory: nothing is written into the robot folder before the final files (Pinocchio's
MJCF reader reads files only: :func:`urma_cli.physics.statics.pinocchio_model` hands it a
temporary one).
"""

from __future__ import annotations

from pathlib import Path

import mujoco

from ..physics.statics import meshless_spec, pinocchio_model
from .mjcf_out import write_mjcf
from .structure import Structure

SCRATCH_KP, SCRATCH_KD = 20.0, 0.5  # gains of a model only measured, never simulated under PD


def structure_spec(name: str, st: Structure, dest: Path, kp: float = SCRATCH_KP,
                   kd: float = SCRATCH_KD) -> mujoco.MjSpec:
    """The meshless MjSpec of the model.xml ``write_mjcf`` writes for ``st`` (``dest``: the
    robot folder, where its relative mesh paths would start)."""
    return meshless_spec(write_mjcf(name, st, kp, kd, dest, []))


def structure_pinocchio(name: str, st: Structure, dest: Path):
    """Pinocchio's model (free flyer first) of :func:`structure_spec`, as ``urma check`` reads it."""
    return pinocchio_model(structure_spec(name, st, dest))
