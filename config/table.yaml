# A single arm on a table (design.parameterization: table): where must one xArm7 stand, and how
# far must it lean towards the canopy, to pick the peppers P of the same task sets?
#   snakemake --cores 2 --configfile config/table.yaml      # -> results/table/
# Only the keys that differ from config/config.yaml. The fidelity study scores the paper's
# dual-arm designs, so it is off here; the arm carries the xArm Gripper model.

results: results/table

design:
  parameterization: table         # rho = (x, y, z [m], tilt_deg): T(x, y, z) · Ry(tilt)
  space:                          # the table mount's default grid, written out
    x: {min: -0.1, max: 0.6, step: 0.025}        # distance to the canopy: 0.4 .. 1.1 m [m]
    y: {min: -0.3, max: 0.3, step: 0.025}        # along the row [m]
    z: {min: 0.0, max: 0.8, step: 0.025}         # table height [m]
    tilt_deg: {min: -30.0, max: 90.0, step: 5.0} # lean towards the ridge (+x) [deg]
  expert: {x: 0.3, y: 0.0, z: 0.3, tilt_deg: 0.0}  # upright, 0.4 m before the canopy

metric:
  arm_arm: false                  # one arm: nothing to pair

fidelity:
  enabled: false
