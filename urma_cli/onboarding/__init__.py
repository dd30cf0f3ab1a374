"""``urma add-robot``: turn a URDF or MJCF file into a registry robot folder.

Modules, in pipeline order:

``xmlsafe``     read the file and refuse unsafe or broken XML (defusedxml)
``source``      the intermediate robot description (links, joints, inertials, shapes)
``urdf``        URDF → source (yourdfpy on the checked XML), with validation
``mjcf_in``     MJCF → source (mujoco.MjSpec)
``geometry``    rigid transforms and mesh → primitive fitting (trimesh)
``pose``        nominal pose: SRDF ``group_state`` or a heuristic
``structure``   merge fixed/locked joints into bodies, FK, trunk / feet / morphology
``kinematics``  the raw description data with Pinocchio
``mjcf_out``    the simulation-ready MJCF (MuJoCo and MJX)
``pipeline``    the whole ``add-robot`` run, written atomically
``scaffold``    control / rewards / randomisation / termination (a colleague's module)
"""
