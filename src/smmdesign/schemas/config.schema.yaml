$schema: "https://json-schema.org/draft/2020-12/schema"
title: smmdesign study configuration
description: >
  Configuration of the smmdesign study (Guri & Kantor): robot, environment, task generator,
  self-motion-manifold resolution, design search space, optimizers and pictures. Every key has a
  default (the paper's setting); a config file only lists what it changes.
  Lengths in metres, angles in degrees where the key ends in _deg, else radians.
type: object
additionalProperties: false
default: {}
$defs:
  vector3:
    type: array
    items: {type: number}
    minItems: 3
    maxItems: 3
  pose:
    description: >
      A frame in the world: origin xyz [m] and URDF roll-pitch-yaw rpy_deg [deg]
      (R = Rz(yaw) Ry(pitch) Rx(roll)); a missing key is zero.
    type: object
    additionalProperties: false
    properties:
      xyz: {$ref: "#/$defs/vector3", description: "Origin in the world [m]."}
      rpy_deg: {$ref: "#/$defs/vector3", description: "Roll, pitch, yaw [deg]."}
  tool:
    description: >
      A tool of one arm: the string 'default' (the arm's default tool), null (no tool: the
      paper's point tool at robot.tool_offset), or capsules in the flange frame with a TCP.
    default: default
    oneOf:
      - {const: default}
      - {type: "null"}
      - type: object
        additionalProperties: false
        required: [capsules]
        properties:
          name: {type: string, description: Label of the tool.}
          tcp:
            description: Tool centre point in the flange frame [m]; replaces robot.tool_offset.
            $ref: "#/$defs/vector3"
            default: [0.0, 0.0, 0.172]
          capsules:
            description: Collision capsules of the tool, segment a-b in the flange frame.
            type: array
            items:
              type: object
              additionalProperties: false
              required: [a, b, radius]
              properties:
                a: {$ref: "#/$defs/vector3", description: "Segment end [m]."}
                b: {$ref: "#/$defs/vector3", description: "Other segment end [m]."}
                radius: {type: number, exclusiveMinimum: 0, description: "Radius [m] (> 0)."}
                allowed_links:
                  description: >
                    Links of the same arm (0 = base .. 7 = flange) this capsule may touch
                    (not checked for self-collision).
                  type: array
                  items: {type: integer, minimum: 0, maximum: 7}
                  default: [7]
  paper_values:
    type: object
    additionalProperties: false
    required: [md, success_rate]
    properties:
      md: {type: number, minimum: 0, description: "Manipulability density (tau_MD / N)."}
      success_rate: {type: number, minimum: 0, maximum: 1, description: "Success rate (0-1)."}
  axis_range:
    type: object
    additionalProperties: false
    required: [min, max, step]
    properties:
      min: {type: number, description: Smallest grid value.}
      max: {type: number, description: Largest grid value (min + k * step for an integer k).}
      step: {type: number, exclusiveMinimum: 0, description: Grid step (> 0).}
properties:
  results:
    description: >
      Folder every output of the workflow goes to, its logs/ and benchmarks/ included: relative
      to the working directory (so that studies of other arms or parameterizations,
      config/panda.yaml, config/iiwa.yaml, sit beside the default one) or absolute (e.g. a
      cluster's scratch disk). Not the working directory itself, no leading ~ (write the
      absolute path), no braces (Snakemake reads them as wildcards).
    type: string
    minLength: 1
    default: results
  robot:
    description: The arm mounted twice (element (i) of the paper).
    type: object
    additionalProperties: false
    default: {}
    properties:
      name:
        description: >
          A packaged arm (smmdesign.robot.load_robot; the default is the paper's), each with
          its description (smmdesign.robot.registry): URDF (capsule collisions), SRDF
          (self-collision pairs), default tool point, ready configuration and, for the
          paper's arm, default tool models. robot.urdf, when set, overrides it.
        enum: [xarm7, panda, iiwa7]
        default: xarm7
      urdf:
        description: >
          URDF of a 7-revolute-joint arm with local-z axes and capsule collision shapes
          (overrides robot.name), e.g. one that `smmdesign add-arm` wrote from any URDF; its
          self-collision pairs come from <stem>.srdf beside it if present, else every
          non-adjacent link pair is checked. null = the packaged arm robot.name. Relative
          paths are relative to the working directory.
        type: ["string", "null"]
        default: null
      tool_offset:
        description: >-
          Tool point in the flange (link 7) frame [m], a 3-vector, or null for the arm's
          default (its description's): its standard gripper's TCP (the paper's arm: its
          gripper's, (0, 0, 0.172); panda: flange 0.107 + Franka Hand TCP 0.1034, (0, 0,
          0.2104); iiwa7: flange 0.045 + Robotiq 2F-85 TCP 0.174, (0, 0, 0.219)), (0, 0, 0)
          for a robot.urdf. The paper does not give it; config/config.yaml sets the paper's
          gripper TCP explicitly.
        type: ["array", "null"]
        items: {type: number}
        minItems: 3
        maxItems: 3
        default: null
      tools:
        description: >
          Tools with collision geometry (smmdesign.robot.tool): pepper is on the arm that grasps
          P (default: the arm's default gripper model, its description's; the paper's arm's
          has TCP 0.172 m), peduncle on the arm that cuts at C (default: the arm's default
          cutter, a simple one with TCP 0.172 m for the paper's arm; an arm without default
          tool models refuses `default`). Their capsules join the arm's
          self-collision, ground and obstacle checks and the arm-arm check; a tool's TCP
          replaces tool_offset. null = no tools (the paper's point tool).
        type: ["object", "null"]
        additionalProperties: false
        default: {pepper: default, peduncle: default}
        properties:
          pepper:
            description: Tool of the arm that grasps P; default = the arm's default gripper.
            $ref: "#/$defs/tool"
            default: default
          peduncle:
            description: Tool of the arm that cuts at C; default = the simple cutter.
            $ref: "#/$defs/tool"
            default: default
  environment:
    description: Ground, ridge canopy and extra obstacles (element (ii)).
    type: object
    additionalProperties: false
    default: {}
    properties:
      ground:
        description: Whether the ground plane z = 0 is an obstacle.
        type: boolean
        default: true
      ridge:
        description: >
          The canopy: a semi-elliptic cylinder along the world y axis standing on the ground.
        type: object
        additionalProperties: false
        default: {}
        properties:
          center:
            description: Centre of the ridge's footprint on the ground [m], (x, y, z).
            $ref: "#/$defs/vector3"
            default: [1.0, 0.0, 0.0]
          height:
            description: Semi-major axis, the plant height [m] (> 0).
            type: number
            exclusiveMinimum: 0
            default: 0.8
          height_is:
            description: >
              How the paper's h is read: semi_axis (h is the vertical semi-axis, the ridge is h
              tall) or full_axis (h is the full major axis of the ellipse, as w is the full minor
              axis, so the ridge is h/2 tall; the default, the reading closest to the paper's
              Table 1, see the docs' fidelity study). Applies to the canopy obstacle and
              the task sampler alike.
            enum: [semi_axis, full_axis]
            default: full_axis
          width:
            description: Full width of the ridge at the ground [m] (> 0).
            type: number
            exclusiveMinimum: 0
            default: 0.6
          length:
            description: Length of the ridge along y [m] (> 0).
            type: number
            exclusiveMinimum: 0
            default: 0.6
      canopy_collision:
        description: >
          What must stay out of the ridge canopy: shoulders (the paper: only the immobile
          shoulders), links (also the links in canopy_links, in the SMM Filter), none (the
          ridge is no obstacle at all).
        enum: [shoulders, links, none]
        default: shoulders
      canopy_links:
        description: >
          Links checked against the ridge in the Filter when canopy_collision is links; the
          default is every moving link except the wrist (links 6, 7) and the tool, which must
          enter the foliage.
        type: array
        items: {type: integer, minimum: 1, maximum: 7}
        uniqueItems: true
        default: [1, 2, 3, 4, 5]
      obstacles:
        description: >
          Extra obstacles for the arms' links and shoulders: boxes {type: box, center,
          half_extents, rpy_deg}, half-spaces {type: halfspace, normal, offset} (the solid
          side is normal . x <= offset), triangle meshes {type: mesh, file (STL/OBJ),
          position, rpy_deg or pose, scale} and fixed objects {type: urdf, file (URDF/SDF),
          position, rpy_deg or pose, scale, geometry}. A file is a path relative to the
          working folder or pybullet_data:RELATIVE/PATH; its content is part of what reruns
          the jobs.
        type: array
        default: []
        items:
          type: object
          additionalProperties: false
          required: [type]
          properties:
            type: {enum: [box, halfspace, mesh, urdf], description: Obstacle shape.}
            center: {$ref: "#/$defs/vector3", description: "Box centre in the world [m]."}
            half_extents:
              $ref: "#/$defs/vector3"
              items: {type: number, exclusiveMinimum: 0}
              description: Half sizes of a box along its local x, y, z [m] (each > 0).
            rpy_deg:
              $ref: "#/$defs/vector3"
              description: Box orientation, URDF roll-pitch-yaw [deg].
            normal: {$ref: "#/$defs/vector3", description: "Half-space normal (non-zero)."}
            offset: {type: number, description: "Half-space offset [m]."}
            file:
              type: string
              minLength: 1
              description: >
                Mesh (STL/OBJ) or object (URDF/SDF) file: relative to the working folder,
                or pybullet_data:RELATIVE/PATH inside PyBullet's data folder.
            position:
              $ref: "#/$defs/vector3"
              description: Mesh or object frame's origin in the world [m] (default 0).
            pose:
              description: Mesh or object frame in the world, a row-major 4 x 4 rigid transform.
              type: array
              minItems: 4
              maxItems: 4
              items: {type: array, minItems: 4, maxItems: 4, items: {type: number}}
            scale:
              description: >
                Factor on the file's coordinates (> 0; a mesh may take one per axis, e.g.
                0.001 for millimetres). Default 1.
              oneOf:
                - {type: number, exclusiveMinimum: 0}
                - {type: array, minItems: 3, maxItems: 3,
                   items: {type: number, exclusiveMinimum: 0}}
            geometry:
              description: Which shapes of a URDF/SDF are the obstacle.
              enum: [collision, visual]
          allOf:
            - if: {properties: {type: {const: box}}}
              then:
                required: [center, half_extents]
                not: {anyOf: [{required: [normal]}, {required: [offset]}, {required: [file]}]}
            - if: {properties: {type: {enum: [mesh, urdf]}}}
              then:
                required: [file]
                not: {anyOf: [{required: [center]}, {required: [half_extents]},
                              {required: [normal]}, {required: [offset]},
                              {allOf: [{required: [pose]}, {required: [position]}]},
                              {allOf: [{required: [pose]}, {required: [rpy_deg]}]}]}
            - if: {properties: {type: {const: mesh}}}
              then: {not: {required: [geometry]}}
            - if: {properties: {type: {const: halfspace}}}
              then:
                required: [normal, offset]
                not: {anyOf: [{required: [center]}, {required: [half_extents]},
                              {required: [rpy_deg]}]}
  tasks:
    description: >
      The task: task sets of N tuples of target poses, one per role (the parameterization
      says which arm reaches which role: dual_arm P and C, table_mount P), made by a generator.
    type: object
    additionalProperties: false
    default: {}
    properties:
      generator:
        description: >
          pepper_ridge (the paper's pepper pairs in the ridge canopy: n_pairs, sigma1, sigma2,
          peduncle_offset, region), from_file (the poses of tasks.file) or surface (poses on
          the mesh of tasks.surface).
        enum: [pepper_ridge, from_file, surface]
        default: pepper_ridge
      file:
        description: >
          from_file: the target file, CSV or JSON (one row per target: tuple, role and either
          x, y, z [m] with a unit quaternion qx, qy, qz, qw, or a row-major 4x4 m00 ... m33) or
          HDF5 (one (N, 4, 4) dataset per role). Relative paths are relative to the working
          directory.
        type: ["string", "null"]
        default: null
      frame:
        description: >
          from_file: the frame the file's poses are given in, world or a pose {xyz, rpy_deg}
          of that frame in the world.
        default: world
        oneOf:
          - {const: world}
          - {$ref: "#/$defs/pose"}
      split:
        description: >
          from_file without heldout_files: the fraction of the file's tuples in the training
          set, drawn with the training set's seed; the other tuples are dealt into the
          n_heldout held-out sets (0 < split <= 1).
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 0.5
      heldout_files:
        description: >
          from_file: the held-out sets' own files (as tasks.file), one per held-out set
          (n_heldout of them); then the whole tasks.file trains and split is not used.
        type: array
        items: {type: string}
        default: []
      surface:
        description: >
          surface: targets of role P on a part's mesh (one arm: the table mount), tool z along the
          inward normal; n_pairs points per set unless spacing is set.
        type: object
        additionalProperties: false
        default: {}
        properties:
          mesh:
            description: The part's STL or OBJ file (relative to the working directory).
            type: ["string", "null"]
            default: null
          pose:
            description: The part's frame in the world.
            $ref: "#/$defs/pose"
            default: {}
          scale:
            description: Mesh units to metres (0.001 for a mesh in mm) (> 0).
            type: number
            exclusiveMinimum: 0
            default: 1.0
          spacing:
            description: >
              null (n_pairs points per set) or the least distance between two targets'
              surface points [m]: as many points as fit (> 0).
            type: ["number", "null"]
            exclusiveMinimum: 0
            default: null
          standoff:
            description: Distance of the tool point from the surface, along the normal [m] (>= 0).
            type: number
            minimum: 0
            default: 0.0
          region:
            description: Keep the points in the world box min ... max [m] (null = unbounded).
            type: object
            additionalProperties: false
            default: {}
            properties:
              min: {type: ["array", "null"], items: {type: number}, minItems: 3, maxItems: 3,
                    default: null, description: "Lower corner [m]."}
              max: {type: ["array", "null"], items: {type: number}, minItems: 3, maxItems: 3,
                    default: null, description: "Upper corner [m]."}
      n_pairs:
        description: >
          Tuples per task set (>= 1): pepper pairs (P_i, C_i), or surface points; from_file
          takes the file's.
        type: integer
        minimum: 1
        default: 20
      n_heldout:
        description: >
          Held-out task sets heldout_00, heldout_01, ... (0 to 100).
        type: integer
        minimum: 0
        maximum: 100
        default: 10
      n_test:
        description: >
          Target pairs of the test set `test` (>= 1): scored for every method of Table 1 (SR
          and MD with confidence intervals, the paired comparisons) and by the fidelity
          study; nothing is chosen on it. Its own seed (seed * 1000 + 998).
        type: integer
        minimum: 1
        default: 1000
      seed:
        description: >
          Base seed of the generator; task set number i (train = 0, heldout_k = 1 + k, test =
          998, expected = 999) uses seed * 1000 + i (smmdesign.task.taskset_seed).
        type: integer
        minimum: 0
        default: 0
      sigma1:
        description: Standard deviation of delta_1, the tilt about x [rad] (>= 0).
        type: number
        minimum: 0
        default: 0.35
      sigma2:
        description: Standard deviation of delta_2, the tilt about y [rad] (>= 0).
        type: number
        minimum: 0
        default: 0.5
      peduncle_offset:
        description: Distance d from pepper centre to cutting point, C_i = P_i Ty(d) [m] (> 0).
        type: number
        exclusiveMinimum: 0
        default: 0.12
      region:
        description: >
          Where in the ridge the pepper centres are drawn, uniformly: the intersection of the
          ridge with every option set. All unset (the default) = the whole canopy volume, with
          the original random stream.
        type: object
        additionalProperties: false
        default: {}
        properties:
          side:
            description: >
              all (both halves) or facing (the half facing the robot: x <= the ridge centre's
              x, in ridge-local coordinates; the default, the paper's "pepper plot section
              assigned to the harvesting robot" and the reading closest to its Table 1).
            enum: [all, facing]
            default: facing
          shell_depth:
            description: >
              null (the whole cross-section) or only points within this distance of the curved
              (elliptic) surface [m] (> 0).
            type: ["number", "null"]
            exclusiveMinimum: 0
            default: null
          z_min:
            description: null or the lowest height above the ridge's base [m] (>= 0).
            type: ["number", "null"]
            minimum: 0
            default: null
          z_max:
            description: null or the highest height above the ridge's base [m] (> z_min).
            type: ["number", "null"]
            exclusiveMinimum: 0
            default: null
  evaluation:
    description: >
      Confidence intervals of the test-set scores and of the paired comparisons
      (smmdesign.evaluate.intervals): Wilson for SR, Newcombe's paired interval and the exact
      McNemar test for SR differences, percentile bootstrap for MD and its differences.
    type: object
    additionalProperties: false
    default: {}
    properties:
      confidence:
        description: Level of every interval, in (0.5, 1).
        type: number
        exclusiveMinimum: 0.5
        exclusiveMaximum: 1
        default: 0.95
      resamples:
        description: Bootstrap resamples per interval (100 to 100000).
        type: integer
        minimum: 100
        maximum: 100000
        default: 2000
      seed:
        description: Seed of the bootstrap resampling (>= 0).
        type: integer
        minimum: 0
        default: 0
  metric:
    description: The dual-arm task metric tau.
    type: object
    additionalProperties: false
    default: {}
    properties:
      pepper_arm:
        description: >
          Which arm reaches the pepper P_i: 0 = the arm at B0 (+y side), as the paper's task
          text reads (default); 1 = the arm at B1 (-y side), as its equation Phi pairs x0 with
          B1. The other arm reaches C_i.
        enum: [0, 1]
        default: 0
      arm_arm:
        description: >
          true: a target pair succeeds only when some (q0, q1) in U_P x U_C has the two arms
          (links and tools) apart, and is scored by the paired criteria M_pair (best
          min(mu0, mu1) over compatible pairs) and MD_pair (min over the arms of the
          arc-weighted mean mu over the compatible pairs); false: the paper's per-arm model.
        type: boolean
        default: true
      free_rotation:
        description: >
          Freedom about the approach axis, per role ("P", "C"): {role: {samples: k}} counts a
          target T of the role as reached in any of the k frames T Rz(2 pi j / k), j = 0..k-1
          (rotated about its tool z axis, e.g. a cutter symmetric about it); its M and MD are
          the best over the rotations, and with arm_arm each arm may take its own rotation.
          A role not listed (or k = 1) has no freedom: the default is the paper's model.
        type: object
        default: {}
        additionalProperties:
          type: object
          additionalProperties: false
          properties:
            samples:
              description: Rotations k about the approach axis (1 = none, up to 360).
              type: integer
              minimum: 1
              maximum: 360
              default: 1
  smm:
    description: Resolution of the sampled self-motion manifolds.
    type: object
    additionalProperties: false
    default: {}
    properties:
      step_deg:
        description: Uniform q7 sweep step [deg] before adaptive refinement (0 < step <= 45).
        type: number
        exclusiveMinimum: 0
        maximum: 45
        default: 0.5
      max_gap_rad:
        description: Refine until consecutive samples of a branch are closer than this [rad].
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 0.02
      method:
        description: >
          Generate implementation of the self-motion manifolds: auto (the closed form where
          it applies, as the arm's description or else its structure says; else
          continuation), closed_form, or continuation (numerical tracer for any serial 7-revolute chain).
        type: string
        enum: [auto, closed_form, continuation]
        default: auto
      mesh_decisions:
        description: >
          Decide the Filter's borderline verdicts on the arm's collision meshes (coal): a
          self-collision or obstacle (half-space, box) rejection whose capsules touch by less
          than their slack over the meshes is kept only if the meshes touch. false: the
          capsules alone (conservative). An arm without collision meshes (a user URDF) keeps
          its capsule verdicts.
        type: boolean
        default: true
      arm_arm_mesh_band:
        description: >
          Arm-arm contacts decided on the collision meshes [m]: > 0 decides contacts with the
          other arm's rigid base, link 7 and tool within their slack, and those of the moving
          links within their slack but at most this band (capsules touching by more stay
          contacts); 0 (default): the capsules alone. Costs seconds per design (docs/results.md).
        type: number
        minimum: 0
        maximum: 0.2
        default: 0.0
      continuation:
        description: >
          Continuation tracer (smmdesign.smm.continuation.ContinuationSettings). Seeds come in
          rounds of damped least-squares IK starts; after min_rounds, seeding stops once
          patience consecutive rounds found no new component (at most max_rounds).
        type: object
        additionalProperties: false
        default: {}
        properties:
          seeds_per_round:
            description: IK starts per seed round (1..4096).
            type: integer
            minimum: 1
            maximum: 4096
            default: 96
          min_rounds:
            description: Seed rounds always run (1 to max_rounds).
            type: integer
            minimum: 1
            maximum: 64
            default: 2
          max_rounds:
            description: Most seed rounds (1..64).
            type: integer
            minimum: 1
            maximum: 64
            default: 16
          patience:
            description: Stop after this many consecutive rounds without a new component.
            type: integer
            minimum: 1
            maximum: 64
            default: 1
          newton_tol:
            description: >
              Pose residual every sample is corrected to: max-norm of (position error [m],
              rotation vector [rad]), in (0, 1e-6].
            type: number
            exclusiveMinimum: 0
            maximum: 1.0e-6
            default: 1.0e-10
          damping:
            description: Initial Levenberg-Marquardt damping of the seed IK, in (0, 1].
            type: number
            exclusiveMinimum: 0
            maximum: 1
            default: 0.05
          dls_iterations:
            description: Iteration cap of one seed IK (10..1000).
            type: integer
            minimum: 10
            maximum: 1000
            default: 100
          cos_turn:
            description: Cosine of the largest tangent turn between samples, in (0, 1).
            type: number
            exclusiveMinimum: 0
            exclusiveMaximum: 1
            default: 0.95
          max_steps:
            description: Step cap of one trace (100 to 1e8).
            type: integer
            minimum: 100
            maximum: 100000000
            default: 200000
          seed:
            description: Seed of the random IK starts (0 to 2^63 - 1).
            type: integer
            minimum: 0
            maximum: 9223372036854775807
            default: 0
  design:
    description: >
      What a design is (its parameterization), where the optimizers search (the discretized
      space over its fields) and the expert's design E.
    type: object
    additionalProperties: false
    default: {}
    properties:
      parameterization:
        description: >
          dual_arm = the paper's two mirrored arms, rho = (x, y, z [m], pitch_deg, camber_deg);
          table = one arm on a table tilted towards the canopy, rho = (x, y, z [m], tilt_deg),
          reaching the peppers P (smmdesign.design).
        enum: [dual_arm, table]
        default: dual_arm
      space:
        description: >
          Search grid per design field {min, max, step}; step must divide max - min. A field
          left out takes the parameterization's default grid (dual_arm: the paper's table x
          [-0.05, 0.70] / 0.025, y [0.20, 0.50] / 0.025, z [0.20, 1.00] / 0.025, pitch_deg and
          camber_deg [-90, 90] / 5); a field the parameterization does not have is an error.
        type: object
        additionalProperties: {$ref: "#/$defs/axis_range"}
        default: {}
      expert:
        description: >
          The human expert's design E, one number per design field ([m] or [deg]); a field left
          out takes the parameterization's default (dual_arm: the paper's x 0.175, y 0.35, z 0.4,
          pitch 0, camber 0).
        type: object
        additionalProperties: {type: number}
        default: {}
  optimizer:
    description: Particle swarm optimization over the grid (element (iv)).
    type: object
    additionalProperties: false
    default: {}
    properties:
      metrics:
        description: >
          Optimizer metrics, one PSO run and one design each: MD (manipulability density), M
          (max manipulability), SR-MD (success rate first, MD breaking ties), MD-E and M-E (the
          expected-performance design of the paper's Eq. 6: MD or M on the large `expected`
          sample of the task distribution), MD-R and M-R (the robust design: MD or M on the
          training set, averaged over robustness.objective_samples sampled builds of the mount).
          The first one also sets B-t's time budget.
        type: array
        items: {enum: [MD, M, SR-MD, MD-E, M-E, MD-R, M-R]}
        minItems: 1
        uniqueItems: true
        default: [MD, M, SR-MD, MD-E, MD-R]
      expected:
        description: >
          The sample of the task distribution that MD-E and M-E are scored on (common random
          numbers: every particle sees the same pairs), drawn like every task set with its own
          seed.
        type: object
        additionalProperties: false
        default: {}
        properties:
          n_pairs:
            description: Pepper pairs of the sample (>= 1).
            type: integer
            minimum: 1
            default: 60
      pso:
        description: pyswarms GlobalBestPSO settings.
        type: object
        additionalProperties: false
        default: {}
        properties:
          n_particles:
            description: Swarm size (>= 1; the paper does not give it).
            type: integer
            minimum: 1
            default: 30
          iterations:
            description: PSO iterations (>= 1).
            type: integer
            minimum: 1
            default: 10
          inertia:
            description: Inertia weight w (>= 0).
            type: number
            minimum: 0
            default: 0.5
          c1:
            description: Cognitive acceleration coefficient (>= 0).
            type: number
            minimum: 0
            default: 2.0
          c2:
            description: Social acceleration coefficient (>= 0).
            type: number
            minimum: 0
            default: 2.0
          seed:
            description: Seed of the initial swarm and of the random coefficients.
            type: integer
            minimum: 0
            default: 0
  baseline:
    description: >
      Baseline B: a manipulability-maximising reactive controller (Haviland & Corke 2020) as the
      inner metric, inside a bounded local design search restarted from random designs.
    type: object
    additionalProperties: false
    default: {}
    properties:
      restarts:
        description: Random initial designs N of the local search (>= 1).
        type: integer
        minimum: 1
        default: 20
      max_evals_per_restart:
        description: Design evaluations allowed per restart (>= 1); 20 x 15 = 300 = one PSO run.
        type: integer
        minimum: 1
        default: 15
      seed:
        description: Seed of the random initial designs.
        type: integer
        minimum: 0
        default: 0
      method:
        description: scipy local optimizer of each restart.
        enum: [Powell, Nelder-Mead]
        default: Powell
      equal_time:
        description: >
          Also run the baseline with the paper's budget, the computation time of one PSO run
          (design B-t; the evaluation seconds of the first optimizer.metrics run spread over the
          same number of workers). Its result depends on the machine's speed.
        type: boolean
        default: true
      budget:
        description: >
          Total budget of the restart search. kind evaluations: value null = restarts x
          max_evals_per_restart (the default, equal evaluations to one PSO run), or a total
          number of evaluations; kind seconds: wall time [s] after which the search stops (null
          = the measured seconds of the PSO run, filled in by the workflow). Restarts continue
          with further random initial designs until the budget is spent.
        type: object
        additionalProperties: false
        default: {}
        properties:
          kind:
            description: evaluations or seconds.
            enum: [evaluations, seconds]
            default: evaluations
          value:
            description: The budget (> 0), or null (see above).
            type: ["number", "null"]
            exclusiveMinimum: 0
            default: null
      controller:
        description: >
          The reactive controller run per arm and target (smmdesign.optimize.mmc.MMCSettings;
          the keys are its field names).
        type: object
        additionalProperties: false
        default: {}
        properties:
          lam:
            description: lambda, the joint-velocity weight of the QP (> 0).
            type: number
            exclusiveMinimum: 0
            default: 0.01
          gain:
            description: Proportional gain of the end-effector pose servo [1/s] (> 0).
            type: number
            exclusiveMinimum: 0
            default: 1.0
          dt:
            description: Control period [s] (> 0).
            type: number
            exclusiveMinimum: 0
            default: 0.05
          max_steps:
            description: Iteration cap per target (>= 1).
            type: integer
            minimum: 1
            default: 300
          pos_tol:
            description: Arrival tolerance on the tool position [m] (> 0).
            type: number
            exclusiveMinimum: 0
            default: 0.001
          ang_tol_deg:
            description: Arrival tolerance on the tool orientation [deg] (0 < tol <= 180).
            type: number
            exclusiveMinimum: 0
            maximum: 180
            default: 1.0
          influence:
            description: Joint-limit damper influence distance [rad] (> safety).
            type: number
            exclusiveMinimum: 0
            default: 0.9
          safety:
            description: Joint-limit damper safety distance [rad] (>= 0, < influence).
            type: number
            minimum: 0
            default: 0.05
          damper_gain:
            description: Joint-limit damper gain [1/s] (> 0, damper_gain * dt < influence - safety).
            type: number
            exclusiveMinimum: 0
            default: 1.0
          qd_max:
            description: Joint speed bound [rad/s] (> 0).
            type: number
            exclusiveMinimum: 0
            default: 3.14
          q_start:
            description: >-
              Start configuration of every controller run [rad], 7 values within the limits,
              or null for the arm's ready configuration (its description's,
              smmdesign.robot.registry; the mid-range of each joint's limits for a robot.urdf).
            type: ["array", "null"]
            items: {type: number}
            minItems: 7
            maxItems: 7
            default: null
          stall_steps:
            description: Stop when the position error has not dropped 0.1 % in this many steps (0 = never).
            type: integer
            minimum: 0
            default: 30
          error:
            description: >
              The scalar spatial error e of the QP's slack cost I/e and of the stall test.
              l2_angle_axis (default): the L2 norm of [position error; angle-axis] (m and rad
              mixed). l1_rpy: Haviland & Corke's example, the L1 sum over the end-effector-frame
              position error and roll-pitch-yaw angles [rad] scaled by pi/180. Arrival always
              uses pos_tol and ang_tol_deg.
            enum: [l2_angle_axis, l1_rpy]
            default: l2_angle_axis
  robustness:
    description: >
      Build tolerances of the mount: each design is scored on the test tuples for `samples`
      sampled builds of its bases (every base off by up to position_m along each of its axes
      and turned by up to angle_deg about a random axis; the same builds for every design),
      and the robust optimizer metrics MD-R and M-R maximise the mean over
      `objective_samples` builds (smmdesign.design.perturbation).
    type: object
    additionalProperties: false
    default: {}
    properties:
      position_m:
        description: Largest position error of a base along each of its axes [m] (>= 0).
        type: number
        minimum: 0
        default: 0.005
      angle_deg:
        description: Largest rotation error of a base [deg], in [0, 180].
        type: number
        minimum: 0
        maximum: 180
        default: 1.0
      samples:
        description: Builds sampled per design for the reported spread (0 = not studied).
        type: integer
        minimum: 0
        default: 3
      objective_samples:
        description: Builds the robust optimizer metrics (MD-R, M-R) average over (>= 1).
        type: integer
        minimum: 1
        default: 4
      seed:
        description: Seed of the builds (>= 0); the same builds for every design.
        type: integer
        minimum: 0
        default: 0
  study:
    description: >
      The optimizer study beyond the paper's single run: PSO runs per (metric, budget, seed),
      all sharing one design cache per metric, their Pareto front and the design landscape.
    type: object
    additionalProperties: false
    default: {}
    properties:
      model:
        description: >
          A partial config (sections robot, environment, metric) merged into the study's for
          every job of the optimizer study and the landscape. The default {} runs them in the
          study's own model (the full model of the default config: arm-arm check, tools),
          sharing the main PSO runs' design caches; {metric: {arm_arm: false}, robot:
          {tools: null}} is the paper's model (point tools, no arm-arm check; cheaper per
          design, docs: performance).
        type: object
        additionalProperties: false
        default: {}
        properties:
          robot: {type: object, default: {}, description: Merged into robot.}
          environment: {type: object, default: {}, description: Merged into environment.}
          metric: {type: object, default: {}, description: Merged into metric.}
      metrics:
        description: Optimizer metrics of the study (a subset of MD, M, SR-MD, MD-E, M-E, MD-R, M-R).
        type: array
        items: {enum: [MD, M, SR-MD, MD-E, M-E, MD-R, M-R]}
        minItems: 1
        uniqueItems: true
        default: [MD, M]
      budgets:
        description: >
          PSO budgets, particles x iterations; the first is the paper's (30 x 10). Runs with the
          same particles and seed and more iterations repeat the shorter run first, so the
          shared cache makes the shorter budgets nearly free.
        type: array
        minItems: 1
        default:
          - {n_particles: 30, iterations: 10}
          - {n_particles: 30, iterations: 15}
          - {n_particles: 30, iterations: 20}
        items:
          type: object
          additionalProperties: false
          required: [n_particles, iterations]
          properties:
            n_particles: {type: integer, minimum: 1, description: Swarm size.}
            iterations: {type: integer, minimum: 1, description: PSO iterations.}
      seeds:
        description: >
          Swarm seeds, one run per seed (3 keep the default run within 20 minutes in the full
          model; 5 or more for a tighter spread).
        type: array
        items: {type: integer, minimum: 0}
        minItems: 1
        uniqueItems: true
        default: [0, 1, 2]
  landscape:
    description: >
      A grid sweep of the design space on the training set (every metric, the success rate and
      the shoulder check of each design), in shards that run as separate jobs.
    type: object
    additionalProperties: false
    default: {}
    properties:
      step:
        description: >
          Step of the swept sub-grid per design field ([m] or [deg]), a multiple of
          design.space's step that divides its range (the design-space step itself sweeps the
          whole grid). A field left out takes the parameterization's default (dual_arm: x 0.15,
          y 0.1, z 0.2, pitch_deg 45, camber_deg 45: 3000 designs; table: x 0.1, y 0.15, z 0.2,
          tilt_deg 30: 1000 designs); a field the parameterization does not have is an error.
        type: object
        additionalProperties: {type: number, exclusiveMinimum: 0}
        default: {}
      shards:
        description: Number of shard jobs the sweep is split into (>= 1).
        type: integer
        minimum: 1
        default: 8
  fidelity:
    description: >
      The fidelity study: the paper's Table-1 designs scored on held-out sets under readings
      of the paper's open choices (each a named partial config override).
    type: object
    additionalProperties: false
    default: {}
    properties:
      enabled:
        description: >
          Run the fidelity study. It scores the paper's dual-arm designs of the paper's arm:
          with another arm or parameterization the workflow skips it (one logged line).
        type: boolean
        default: true
      paper_designs:
        description: >
          The paper's Table-1 designs with the paper's values beside them: train (MD, SR) and
          the held-out means (MD*, SR*); success rates 0-1.
        type: array
        minItems: 1
        items:
          type: object
          additionalProperties: false
          required: [name, rho, train, heldout]
          properties:
            name: {type: string, description: "Method name (MD, M, E, B)."}
            rho:
              description: The design, x, y, z [m], pitch_deg, camber_deg [deg].
              type: object
              additionalProperties: false
              required: [x, y, z, pitch_deg, camber_deg]
              properties:
                x: {type: number}
                y: {type: number}
                z: {type: number}
                pitch_deg: {type: number}
                camber_deg: {type: number}
            train: {$ref: "#/$defs/paper_values"}
            heldout: {$ref: "#/$defs/paper_values"}
        default:
          - {name: MD, rho: {x: 0.3, y: 0.2, z: 0.5, pitch_deg: 90.0, camber_deg: 25.0},
             train: {md: 0.039, success_rate: 1.0}, heldout: {md: 0.0291, success_rate: 0.782}}
          - {name: M, rho: {x: 0.275, y: 0.25, z: 0.65, pitch_deg: 90.0, camber_deg: 25.0},
             train: {md: 0.035, success_rate: 0.95}, heldout: {md: 0.0269, success_rate: 0.809}}
          - {name: E, rho: {x: 0.175, y: 0.35, z: 0.4, pitch_deg: 0.0, camber_deg: 0.0},
             train: {md: 0.022, success_rate: 0.70}, heldout: {md: 0.0201, success_rate: 0.641}}
          - {name: B, rho: {x: 0.65, y: 0.44, z: 0.39, pitch_deg: 132.0, camber_deg: -1.0},
             train: {md: 0.035, success_rate: 0.65}, heldout: {md: 0.0298, success_rate: 0.609}}
      base:
        description: >
          The literal reading every variant but `default` starts from (a partial config merged
          into the study's before the variant's override): peppers in the whole canopy volume,
          h the semi-axis, B0 reaches P, the paper's arm's gripper tool, the paper's tilt noise. So a
          variant names all the choices it differs in from that reading, whatever the study's
          own defaults are.
        type: object
        default:
          tasks:
            region: {side: all, shell_depth: null, z_min: null, z_max: null}
            sigma1: 0.35
            sigma2: 0.5
          environment: {ridge: {height_is: semi_axis}}
          metric: {pepper_arm: 0}
          robot: {tool_offset: [0.0, 0.0, 0.172]}
      paper_model:
        description: >
          Applied to every variant, `default` included (and after the base and the override):
          the switches that make the study's model the paper's, so that the fidelity numbers
          compare like with like: our extensions off (arm-arm collision, tool geometry, the
          forearm kept out of the canopy) and the paper's pepper task whatever the study's.
        type: object
        default:
          tasks: {generator: pepper_ridge}
          metric: {arm_arm: false}
          robot: {tools: null}
          environment: {canopy_collision: shoulders}
      variants:
        description: >
          Readings of the paper's open choices: {name, override}, the override a partial config
          merged into the study's after `base` and validated again. `default` (no base, no
          override) is the study's own reading.
        type: array
        minItems: 1
        items:
          type: object
          additionalProperties: false
          required: [name]
          properties:
            name: {type: string, description: Variant name.}
            override: {type: object, default: {}, description: Partial config.}
        default:
          - {name: default}
          - {name: literal}
          - {name: facing, override: {tasks: {region: {side: facing}}}}
          - {name: shell_10cm, override: {tasks: {region: {shell_depth: 0.1}}}}
          - {name: band_20_60cm, override: {tasks: {region: {z_min: 0.2, z_max: 0.6}}}}
          - {name: no_tilt_noise, override: {tasks: {sigma1: 0.0, sigma2: 0.0}}}
          - {name: full_axis, override: {environment: {ridge: {height_is: full_axis}}}}
          - {name: pepper_B1, override: {metric: {pepper_arm: 1}}}
          - {name: no_tool, override: {robot: {tool_offset: [0.0, 0.0, 0.0]}}}
          - {name: facing+full_axis,
             override: {tasks: {region: {side: facing}},
                        environment: {ridge: {height_is: full_axis}}}}
          - {name: facing+full_axis+pepper_B1,
             override: {tasks: {region: {side: facing}}, metric: {pepper_arm: 1},
                        environment: {ridge: {height_is: full_axis}}}}
          - {name: facing+full_axis+no_tilt_noise,
             override: {tasks: {region: {side: facing}, sigma1: 0.0, sigma2: 0.0},
                        environment: {ridge: {height_is: full_axis}}}}
  render:
    description: Pictures of the designs (PyBullet TinyRenderer).
    type: object
    additionalProperties: false
    default: {}
    properties:
      width:
        description: Image width [px] (16 to 4096).
        type: integer
        minimum: 16
        maximum: 4096
        default: 1600
      height:
        description: Image height [px] (16 to 4096).
        type: integer
        minimum: 16
        maximum: 4096
        default: 1200
      inset:
        description: Size of the top-view inset of a design picture, as a fraction of the picture (0.1 to 0.5).
        type: number
        minimum: 0.1
        maximum: 0.5
        default: 0.3
      ghosts:
        description: Configurations drawn translucent along the feasible SMM in the ghost render (1 to 32).
        type: integer
        minimum: 1
        maximum: 32
        default: 10
      viewer_configs:
        description: Configurations per arm and pair that the offline viewer's slider visits, spread along the feasible SMM (2 to 500).
        type: integer
        minimum: 2
        maximum: 500
        default: 60
      mesh_cell:
        description: Vertex-clustering cell [m] that decimates the viewer's arm meshes (0 keeps them whole; up to 0.02).
        type: number
        minimum: 0
        maximum: 0.02
        default: 0.004
