{kp: 80.0, kd: 2.0, sigma_a: 0.75}
