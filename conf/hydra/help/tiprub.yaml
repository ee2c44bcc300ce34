# python -m pipeline --help: what a user needs to start, instead of Hydra's 250-line config dump
app_name: tiprub
header: |-
  tiprub: blade-loss and tip-rub dynamics of a flexible bladed rotor (S.K. Sinha's model).
  Results go to outputs/runs/<time>/ (a run) or outputs/sweeps/<time>/<job>/ (a sweep, -m).
footer: |-
  The whole config with every key, its default and its unit (in the comments of conf/config.yaml and
  the group files): python -m pipeline --cfg job   (add overrides to see their effect)
  One group's options: python -m pipeline --cfg job --package rub
  Hydra's own options: python -m pipeline --hydra-help     README.md: the model, units, faults, timings.
template: |-
  ${hydra.help.header}

  Usage:
    python -m pipeline [key=value ...]            one run (default: stage=[modal,transient])
    python -m pipeline -m key=a,b,c [...]         a sweep over every combination, aggregated at its end
    python -m pipeline -m clearance=1,2,5,12      the clearance study of Figs. 13-15 (clearance in cm)

  Stages (stage=NAME or stage=[NAME,NAME]):
    modal       Tables 2-4, system modes, Campbell diagram (Fig. 7), unbalance response (Fig. 6)
    stability   eigenvalues and log decrement over speed (Eqs. 39-45, Fig. 16)
    transient   the blade-loss run-down with rub (Figs. 8-12)
    stiffness   aggregate a finished sweep: stage=stiffness sweep_dir=outputs/sweeps/<time> (Figs. 13-15)

  Config groups (group=option; experiments are added with a plus: +experiment=NAME or +experiment=[a,b]):
  $APP_CONFIG_GROUPS

  Experiments (+experiment=NAME): paper (the paper's choices: shaft basis, frozen blade angles, ...),
    converged (twice the functions), clearance_study, filler_study (Fig. 9), full_rub (Fig. 16).

  Launchers for sweeps (hydra/launcher=NAME):
    fork            the default: a job per core, each forked from this process (starts in milliseconds
                    with tiprub loaded; a killed job loses only itself; hydra.launcher.n_jobs=N)
    basic           one job after the other in this process (Hydra's default)
    joblib          local parallel jobs, one per core, each worker importing anew (pip install -e ".[parallel]")
    submitit_local  one process per job on this machine (a killed job loses only itself)
    cluster         Slurm via submitit (conf/hydra/launcher/cluster.yaml; pip install -e ".[cluster]")

  Often used keys: clearance [cm], rotor.speed_rpm [rpm], transient.duration [s], model.blade_model
  (modal | exact), rub.case_stiffness [N/m], integrator.step (auto | [s]), resume=true (finish a sweep).

  ${hydra.help.footer}
