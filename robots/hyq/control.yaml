{kp: 93.199, kd: 2.33, sigma_a: 0.5}
