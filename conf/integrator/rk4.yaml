# The integrator (solvers.rk.Integrator; keys = its fields): classical fourth-order Runge-Kutta with a
# fixed step; the base that the other options extend.
method: rk4                   # rk4 | rk6 (Butcher's sixth order, the paper's choice)
step: auto                    # fixed time step [s], or auto: the round number below half the method's stability
                              # limit on the linearised rotor with the tips on the case and a 50th of the contact
                              # period (solvers/transient/stepping.py; 2e-5 s for the default rotor). A fixed step
                              # beyond the limit is refused (benchmarks/step_study.py: the step-size study)
tolerance: 1.0e-3             # error-controlled methods (rk43, dp54): the local error allowed per step, relative
                              # to the state's size [-]
absolute_tolerance: 1.0e-5    # ... and absolute [m] (rates: per second of the top spin; angles: per metre of tip
                              # radius)
