"""``urma add-robot``: turn a URDF or MJCF file into a registry robot folder.

Modules, in pipeline order:

``xmlsafe``     read the file and refuse unsafe or broken XML (defusedxml)
``source``      the intermediate robot description (links, joints, inertials, shapes)
``urdf``        URDF → source (yourdfpy on the checked XML), with validation
``mjcf_in``     MJCF → source (mujoco.MjSpec)
``geometry``    rigid transforms and mesh → primitive fitting (trimesh)
``pose``        nominal pose: SRDF ``group_state`` or a heuristic (IK leg stance)
``structure``   the simulation structure: joints, drop height, morphology, built from
``bodies``      rigid clusters of links, their nominal poses and merged inertials
``collisions``  collision primitives of every link
``feet``        the foot links and their geoms
``balance``     the centre of mass over point feet (nominal-pose adjustment)
``kinematics``  the raw description data with Pinocchio
``mjcf_out``    the simulation-ready MJCF (MuJoCo and MJX)
``models``      MuJoCo's and Pinocchio's models of the structure, in memory
``scaffold``    control / rewards / randomisation / termination (a colleague's module)
``verdict``     ``can_stand``: ``urma check``'s own tests on the staged folder
``folder_write`` the robot folder, staged and renamed into place (nothing left on failure)
``pipeline``    the whole ``add-robot`` run

The statics (feed-forward, contact forces, the hold run) are :mod:`urma_cli.physics`.
"""
