# Slurm cluster launcher (hydra-submitit-launcher): python -m pipeline -m hydra/launcher=cluster clearance=1,2,5,12
# Needs `pip install -e ".[cluster]"` and srun/sbatch on the login node. One job = one transient (a few s
# of CPU after the first compile): small allocations, many array tasks. Set partition/account for your site.
defaults:
  - submitit_slurm

timeout_min: 30
cpus_per_task: 1
tasks_per_node: 1
mem_gb: 4
nodes: 1
partition: null
account: null
array_parallelism: 64
setup:
  - export OPENBLAS_NUM_THREADS=1
