"""Evaluation and deployment of trained runs (``urma eval``, ``finetune``, ``plot``, ``render``,
``export``).

Modules: :mod:`.runs` (finding runs and checkpoints), :mod:`.policy` (a run's deterministic
actor, adapted to any robot set), :mod:`.transforms` (dropped observations, perturbed and
shuffled descriptions), :mod:`.evaluation` (the evaluation loop and its metrics),
:mod:`.finetune` (continuing a run on new robots with lr/3), :mod:`.plotting`,
:mod:`.render` (offscreen MuJoCo video) and :mod:`.onnx_export` (ONNX + deployment manifest).
Heavy imports (JAX, MuJoCo) happen inside these modules, never here.
"""
