T: 0.1
N: 16
step_period: 0.8
double_support: 0.1
