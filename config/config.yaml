# smmdesign study: the paper's experiment (Guri & Kantor; docs/method.md).
# Every key is optional: a missing key takes the default of
# workflow/schemas/config.schema.yaml, which is also where each key is described.
# Lengths in metres; angles in degrees where the key ends in _deg, else radians.

results: results                  # folder of every output (another study: another folder)

robot:
  # name: xarm7                   # packaged arm: xarm7 | panda | iiwa7 (URDF + SRDF)
  urdf: null                      # URDF of a 7-revolute arm (overrides name; <stem>.srdf beside
  #                               #   it gives the self-collision pairs); null = robot.name
  tool_offset: [0.0, 0.0, 0.172]  # tool point in the flange frame [m]: xArm Gripper TCP;
  #                               #   null = the arm's standard gripper TCP (robot.registry)
  # tools:                        # tools with collision capsules (smmdesign.robot.tool);
  #   pepper: default             #   on the arm grasping P: xArm Gripper model (TCP 0.172 m)
  #   peduncle: default           #   on the arm cutting at C: simple cutter (TCP 0.172 m)
  #                               # null = the paper's point tool; or {name, tcp: [x, y, z],
  #                               #   capsules: [{a: [..], b: [..], radius: r, allowed_links: [7]}]}

environment:
  ground: true                    # the ground plane z = 0 is an obstacle
  ridge:                          # canopy: semi-elliptic cylinder along y, standing on the ground
    center: [1.0, 0.0, 0.0]       # centre of its footprint [m]
    height: 0.8                   # h, plant height [m]
    height_is: full_axis          # h is the ellipse's full major axis (ridge h/2 tall, as w is
                                  #   the full width; docs: fidelity study) or semi_axis (h tall)
    width: 0.6                    # w, full width at the ground [m]
    length: 0.6                   # l, extent along y, y in [-l/2, l/2] around the centre [m]
  # canopy_collision: shoulders   # out of the ridge: shoulders (paper) | links | none
  # canopy_links: [1, 2, 3, 4, 5] # links kept out of the ridge with 'links' (not wrist, tool)
  obstacles: []                   # extra obstacles: {type: box, center: [..], half_extents: [..],
                                  #   rpy_deg: [..]} or {type: halfspace, normal: [..], offset: d}

tasks:
  n_pairs: 20                     # pepper pairs (P_i grasp, C_i cut) per task set
  n_heldout: 10                   # held-out task sets heldout_00 .. heldout_09
  n_test: 1000                    # the test set: scored for every method, never chosen on
  seed: 0                         # base seed: set i (train 0, heldout_k 1+k, test 998) uses seed*1000+i
  sigma1: 0.35                    # std of delta_1, tilt about x [rad]
  sigma2: 0.5                     # std of delta_2, tilt about y [rad]
  peduncle_offset: 0.12           # d: C_i = P_i * Ty(d) [m]
  region:                         # where pepper centres are drawn (uniform); all unset = volume
    side: facing                  # facing: the half facing the robot (x <= ridge centre), or all
    shell_depth: null             # null, or only within this depth of the curved surface [m]
    z_min: null                   # null, or the lowest height above the ridge base [m]
    z_max: null                   # null, or the highest height above the ridge base [m]

evaluation:                       # intervals of the test set and the paired comparisons
  confidence: 0.95                # level of every interval
  resamples: 2000                 # bootstrap resamples (MD and its paired differences)
  seed: 0                         # seed of the bootstrap

metric:
  pepper_arm: 0                   # arm reaching P_i: 0 = B0 (+y, the task text), 1 = B1 (eq. Phi)
  # arm_arm: true                 # pairs need a collision-free (q0, q1); false = the paper

smm:
  step_deg: 0.5                   # uniform q7 sweep step of the self-motion manifolds [deg]
  max_gap_rad: 0.02               # adaptive refinement: max joint-space gap between samples [rad]
  # method: auto                  # Generate: auto | closed_form | continuation (any 7R chain)
  # mesh_decisions: true          # Filter rejections within the capsules' slack decided on the
  #                               #   collision meshes (false: capsules alone)
  # arm_arm_mesh_band: 0.0        # > 0: arm-arm contacts on the meshes, moving parts within this
  #                               #   band [m] (0.02 fits two Pandas; seconds per design)
  # continuation:                 # numerical tracer (method continuation, or auto off the xArm7)
  #   seeds_per_round: 96         # damped least-squares IK starts per seed round
  #   min_rounds: 2               # seed rounds always run
  #   max_rounds: 16              # most seed rounds
  #   patience: 1                 # stop after this many rounds without a new component
  #   newton_tol: 1.0e-10         # pose residual of every sample [m, rad]
  #   damping: 0.05               # initial Levenberg-Marquardt damping of the seed IK
  #   dls_iterations: 100         # iteration cap of one seed IK
  #   cos_turn: 0.95              # cosine of the largest tangent turn between samples
  #   max_steps: 200000           # step cap of one trace
  #   seed: 0                     # seed of the random IK starts

design:
  parameterization: dual_arm      # the paper's two mirrored arms; table: one arm on a table,
                                  #   rho = (x, y, z, tilt_deg) (smmdesign.design.TableMount)
  space: {}                       # the discretized search space; a field left out takes the
                                  #   parameterization's grid, for dual_arm the paper's table:
  #   x: {min: -0.05, max: 0.70, step: 0.025}        # forward offset [m]
  #   y: {min: 0.20, max: 0.50, step: 0.025}         # half shoulder width [m]
  #   z: {min: 0.20, max: 1.00, step: 0.025}         # shoulder height [m]
  #   pitch_deg: {min: -90.0, max: 90.0, step: 5.0}  # pitch theta [deg]
  #   camber_deg: {min: -90.0, max: 90.0, step: 5.0} # mirrored camber xi [deg]
  expert: {}                      # the human expert's design E; {} = the parameterization's,
                                  #   for dual_arm the paper's x 0.175, y 0.35, z 0.4 [m],
                                  #   pitch 0, camber 0 [deg]

optimizer:
  metrics: [MD, M, SR-MD, MD-E, MD-R]  # one PSO run and design each: MD density, M maximum,
                                  #   SR-MD reach first (MD breaks ties), MD-E Eq. 6 (M-E too),
                                  #   MD-R robust: mean over sampled builds (M-R too)
  pso:                            # pyswarms GlobalBestPSO, positions snapped to the grid
    n_particles: 30               # swarm size (not given by the paper)
    iterations: 10                # PSO iterations
    inertia: 0.5                  # inertia weight w
    c1: 2.0                       # cognitive coefficient
    c2: 2.0                       # social coefficient
    seed: 0                       # seed of the swarm
  expected:                       # MD-E, M-E: the sample of the task distribution (Eq. 6)
    n_pairs: 60                   # pepper pairs, the same for every particle

robustness:                       # build tolerances of the mount (smmdesign.design.perturbation)
  position_m: 0.005               # largest base position error along each base axis [m]
  angle_deg: 1.0                  # largest base rotation error [deg]
  samples: 3                      # builds per design for the reported spread (0 = off)
  objective_samples: 4            # builds MD-R / M-R average over
  seed: 0                         # the same builds for every design

study:                            # the optimizer study: one PSO run per (metric, budget, seed)
  model: {}                       # merged into robot/environment/metric for the study and the
  #                               #   landscape: {} = the study's own (full) model; the paper's:
  #                               #   {metric: {arm_arm: false}, robot: {tools: null}}
  metrics: [MD, M]                # optimizer metrics studied
  budgets:                        # particles x iterations; the first is the paper's
    - {n_particles: 30, iterations: 10}
    - {n_particles: 30, iterations: 15}
    - {n_particles: 30, iterations: 20}
  seeds: [0, 1, 2]                # swarm seeds (3 seeds and 20 iterations at most keep the
  #                               #   default run within 20 minutes in the full model; 5 seeds
  #                               #   for a tighter spread)

landscape:                        # grid sweep of a sub-grid of design.space, in shards
  step: {}                        # sub-grid step per field, multiples of the grid; {} = the
                                  #   parameterization's, for dual_arm x 0.15, y 0.1, z 0.2 [m],
                                  #   pitch 45, camber 45 [deg]
  shards: 8                       # jobs; config/landscape_full.yaml sweeps the whole grid

baseline:                         # B: Haviland & Corke (2020) controller inside a local search
  equal_time: true                # also B-t: the paper's budget, one PSO run's time
  restarts: 20                    # N random initial designs
  max_evals_per_restart: 15       # design evaluations per restart (20 x 15 = one PSO run)
  seed: 0                         # seed of the initial designs
  method: Powell                  # scipy local optimizer per restart (Powell or Nelder-Mead)
  budget:                         # total budget of the restart search
    kind: evaluations             # evaluations or seconds (wall time)
    value: null                   # evaluations: null = restarts x max_evals_per_restart;
                                  #   seconds: null = the PSO run's measured seconds
  controller:                     # keys are the fields of smmdesign.optimize.mmc.MMCSettings
    lam: 0.01                     # lambda, weight of joint velocities in the QP
    gain: 1.0                     # proportional pose-servo gain [1/s]
    dt: 0.05                      # control period [s]
    max_steps: 300                # iteration cap per target
    pos_tol: 0.001                # arrival tolerance, position [m]
    ang_tol_deg: 1.0              # arrival tolerance, orientation [deg]
    influence: 0.9                # joint-limit damper influence distance [rad]
    safety: 0.05                  # joint-limit damper safety distance [rad]
    damper_gain: 1.0              # joint-limit damper gain [1/s]
    qd_max: 3.14                  # joint speed bound [rad/s]
    q_start: null                 # start configuration [rad]; null = the arm's ready one
    #                             #   (xarm7: [0, -0.3, 0, 0.9, 0, 1.2, 0]; smmdesign.robot.registry)
    stall_steps: 30               # stop when the error stalls this many steps (0 = never)
    error: l2_angle_axis          # e of the slack cost: l2_angle_axis, or l1_rpy (H&C's example)

fidelity: {}                      # the paper's Table-1 designs under readings of its open choices
  # paper_designs: [...]          # default: MD, M, E, B with the paper's Table-1 values
  # variants: [...]               # default: `default` (no override), every single reading and
  #                               #   the promising combinations (see the schema); each is
  #                               #   {name: facing, override: {tasks: {region: {side: facing}}}}

render:
  width: 1600                     # picture width [px]
  height: 1200                    # picture height [px]
  # inset: 0.3                    # top-view inset of a design picture, fraction of its size
  # ghosts: 10                    # configurations in the ghost render along the feasible SMM
  # viewer_configs: 60            # viewer: configurations per arm and pair on the slider
  # mesh_cell: 0.004              # viewer: mesh decimation cell [m] (0 = full meshes)
