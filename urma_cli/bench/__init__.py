"""Speed figures behind ``urma bench`` (never pass/fail tests): ``env_speed`` (the CPU env
against raw batched MuJoCo physics) and ``mjx_speed`` (the MJX env as one jitted scan)."""
