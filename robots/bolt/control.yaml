{kp: 35.0, kd: 1.0, sigma_a: 0.6}
