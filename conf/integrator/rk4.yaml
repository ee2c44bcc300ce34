# The integrator (solvers.rk.Integrator; keys = its fields): classical fourth-order Runge-Kutta with a
# fixed step; the base that the other options extend.
method: rk4                   # rk4 | rk6 (Butcher's sixth order, the paper's choice)
step: auto                    # fixed time step [s], or auto: the round number below half the method's stability
                              # limit on the linearised rotor with the tips on the case and a 50th of the contact
                              # period (solvers/transient/stepping.py; 2e-5 s for the default rotor). A fixed step
                              # beyond the limit is refused (benchmarks/step_study.py: the step-size study)
