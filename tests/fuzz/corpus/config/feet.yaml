foot_length: 0.22  # m
foot_width: 0.14
cop_margin: 0.04
placement_x: [-0.28, -0.2, 0.0, 0.2, 0.28]
placement_y: [-0.2, -0.3, -0.4, -0.3, -0.2]
first_swing: left
