# The spin-speed law (solvers.transient.SpeedProfile; keys = its fields) and the base that the other
# speed options extend. Torque balance (Eq. 25): J dOmega/dt = drive - gas - rub torques, J the rotor's
# polar inertia (shaft, disk, blades).
kind: torque_balance          # constant | constant_deceleration | exponential | table | torque_balance
deceleration: 1000.0          # constant_deceleration: rate [rpm/s] (negative: acceleration)
time_constant: 1.0            # exponential: Omega = Omega_0 exp(-t / tau) [s]
table_time: [0.0, 1.0]        # table: times [s], increasing
table_speed: [3000.0, 2000.0] # table: speeds [rpm], one per time
gas_torque: 1.5e5             # torque_balance: fan load torque at rotor.speed_rpm [N m], scales as Omega^2; not in the paper
drive_torque: 0.0             # torque_balance: drive after the loss [N m] (0: the engine stalls)
min_speed: 0.0                # the run-down stops decelerating at this speed [rpm]
spin_reaction: true           # torque_balance: the unbalances' reaction on the spin, -m_r e_t . c'' (not in the
                              # paper's Eq. 25, false there; see docs/paper-notes.md, "Spin reaction")
