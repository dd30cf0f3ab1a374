{kp: 20.0, kd: 0.5, sigma_a: 0.25}
