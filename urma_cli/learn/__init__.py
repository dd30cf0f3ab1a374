"""The learner: networks (URMA and baselines), PPO, trainer, checkpoints, run logs."""
