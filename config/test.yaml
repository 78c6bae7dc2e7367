# Tiny study for CI and tests: the whole DAG in well under two minutes.
# Only the keys that differ from config/config.yaml; everything else keeps its default.

tasks:
  n_pairs: 3                      # 3 pepper pairs per task set
  n_heldout: 2                    # heldout_00 and heldout_01

smm:
  step_deg: 4.0                   # coarse q7 sweep [deg]
  max_gap_rad: 0.2                # coarse refinement [rad]

optimizer:
  pso:
    n_particles: 4                # 4 particles
    iterations: 2                 # 2 iterations

baseline:
  restarts: 2                     # 2 random initial designs
  max_evals_per_restart: 4        # 4 design evaluations each
  controller:
    max_steps: 60                 # short controller runs

render:
  width: 320                      # small pictures [px]
  height: 240
