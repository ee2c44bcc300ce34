# The integrator (solvers.rk.Integrator; keys = its fields): classical fourth-order Runge-Kutta with a
# fixed step; the base that the other options extend.
method: rk4                   # rk4 | rk6 (Butcher's sixth order, the paper's choice)
step: 2.0e-5                  # fixed time step [s] (step-size study: benchmarks/step_study.py)
