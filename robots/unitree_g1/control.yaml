{kp: 45.0, kd: 1.0, sigma_a: 0.5}
