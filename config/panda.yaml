# The pepper study with two Franka Emika Panda arms in the paper's dual-arm mount.
#   snakemake --cores 2 --configfile config/panda.yaml      # -> results/panda/
# Only the keys that differ from config/config.yaml. The arm is the packaged description made
# from pybullet_data's franka_panda/panda.urdf (smmdesign.robot.load_robot("panda")); its SMMs
# come from the continuation tracer (the closed form is the xArm7's).

results: results/panda

robot:
  name: panda
  tool_offset: null               # the Panda's default: flange 0.107 m + Franka Hand TCP 0.1034 m
  tools: null                     # point tools (the tool models are xArm geometry)

smm:
  arm_arm_mesh_band: 0.02         # arm-arm contacts within 2 cm decided on the meshes: the
  #                               #   capsules of the two link 7s, rigid for a target at the
  #                               #   task's 12 cm offset, always overlap; the meshes need not

optimizer:                        # the mesh band costs ~0.7 s per design: three main runs
  metrics: [MD, M, SR-MD]

robustness:
  samples: 0                      # no build-tolerance spread (time)

baseline:
  controller:                     # the start of earlier Panda runs, kept so that their numbers
    q_start: [0.0, -0.3, 0.0, -1.8, 0.0, 1.5, 0.0]  # stay; null = Franka's ready pose

study:                            # a smaller optimizer study than the xArm7's (time), in the
  model:                          #   paper's model: in the full model with the mesh band every
    metric: {arm_arm: false}      #   design costs ~0.7 s, some 5,000 designs
    robot: {tools: null}
  budgets:
    - {n_particles: 30, iterations: 10}
    - {n_particles: 30, iterations: 25}
  seeds: [0, 1, 2]
# The fidelity study (the paper's xArm7 designs) is skipped for this arm, with one logged line.
