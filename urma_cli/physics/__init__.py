"""Physics of a robot standing still, shared by ``urma add-robot`` and ``urma check``.

Every function takes a compiled MuJoCo model (and, where Pinocchio is used, a Pinocchio model)
plus arrays or a :class:`~.stance.Stance`, never a registry folder:

``stance``   the names and nominal values of a robot record, resolved in a MuJoCo model
``statics``  the Pinocchio model, gravity and vertical contact Jacobians, the contact-force
             solve, torque limits and the feed-forward that holds the nominal pose
``hold``     the one hold run (constant ctrl from the nominal state), stiffened gains, and the
             linear stability of the held stance
"""
