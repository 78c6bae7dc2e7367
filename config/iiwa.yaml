# The pepper study with two KUKA LBR iiwa arms in the paper's dual-arm mount.
#   snakemake --cores 2 --configfile config/iiwa.yaml       # -> results/iiwa/
# Only the keys that differ from config/config.yaml. The arm is the packaged description made
# from pybullet_data's kuka_iiwa/model.urdf (smmdesign.robot.load_robot("iiwa7")); that model's
# link lengths are the LBR iiwa 14 R820's (0.36/0.42/0.40 m), not the iiwa 7 R800's. Its SMMs
# come from the continuation tracer (the closed form is the xArm7's).
# With the arm-arm check (metric.arm_arm) no pair fits: at the task's C = P * Ty(0.12) the two
# wrists' link-6 meshes always intersect (they need 0.129 m; docs/results.md).

results: results/iiwa

robot:
  name: iiwa7
  tool_offset: null               # the iiwa's default: flange 0.045 m + Robotiq 2F-85 TCP 0.174 m
  tools: null                     # point tools (the tool models are xArm geometry)

baseline:
  controller:                     # the start of earlier iiwa runs (the xArm7's ready pose), kept
    q_start: [0.0, -0.3, 0.0, 0.9, 0.0, 1.2, 0.0]  # so that their numbers stay; null = the
  #                               #   iiwa's ready pose (0, 0.1, 0, -1.2, 0, 1.6, 0)

study:                            # a smaller optimizer study than the xArm7's (time), in the
  model:                          #   paper's model: in the full model no pair fits, every
    metric: {arm_arm: false}      #   design scores 0
    robot: {tools: null}
  budgets:
    - {n_particles: 30, iterations: 10}
    - {n_particles: 30, iterations: 25}
  seeds: [0, 1, 2]
# The fidelity study (the paper's xArm7 designs) is skipped for this arm, with one logged line.
